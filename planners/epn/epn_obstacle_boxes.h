// The configuration-space box of each obstacle a collision checker holds, by id: a
// contact names only the obstacle it met, and counting obstacle regions (epn_path.h)
// needs its box. Filed once a tick, the world being taken to stay as it is until the
// next, it answers without walking the grid again or scanning the moving obstacles.
//
// An id that several obstacles carry (a static id twice, or a static and a moving one) is
// not answered: which box is meant then depends on the segment, and the caller decides
// by the walk. Neither are ids so sparse that a table by id would be mostly empty.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/collision/collision_checker.h"

namespace replan::planners {

struct FiledBox {
  geometry::Box box;
  bool static_obstacle = false;
};

class EpnObstacleBoxes {
 public:
  // Files the checker's obstacles as they are now; the checker must outlive the answers.
  void file(const geometry::CollisionChecker& known);
  // The box of the one obstacle carrying `id`; nothing when none or several do, or when
  // the ids filed were too sparse.
  std::optional<FiledBox> find(geometry::ObstacleId id) const;

 private:
  enum class Kind : std::uint8_t { none, static_obstacle, moving, several };
  struct Entry {
    std::uint32_t slot = 0;  // in the static or the moving obstacles' list
    Kind kind = Kind::none;
  };
  void add(geometry::ObstacleId id, std::size_t slot, Kind kind);

  const geometry::CollisionChecker* known_ = nullptr;
  std::vector<Entry> by_id_;  // empty when the ids are too sparse
};

}  // namespace replan::planners
