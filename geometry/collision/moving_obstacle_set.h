// The obstacles whose positions change every tick, kept apart from the static index.
// They are filed by slot in a uniform grid of their own, so a query reads only the
// obstacles near the segment: its cost stays flat from tens to thousands of obstacles.
// Moving one is a store when it stays in the same cells, and otherwise a few swaps in
// the cells it leaves and enters; an id finds its slot by hash.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "geometry/collision/collision_work.h"
#include "geometry/collision/static_obstacle_index.h"
#include "geometry/collision/uniform_grid.h"
#include "geometry/exact/contact.h"

namespace replan::geometry {

class MovingObstacleSet {
 public:
  // As StaticObstacleIndex: the grid spans `domain`, boxes beyond it go to the edge cells.
  MovingObstacleSet(const Box& domain, double cell_size);

  // Inserts the obstacle, or moves it if the id is already present.
  void set(ObstacleId id, const Box& box);
  void erase(ObstacleId id);
  // In the order they were first set (planners iterate it).
  const std::vector<IndexedBox>& boxes() const { return boxes_; }

  // The queries add the cells they read and the squares they test to `work`.
  bool is_free(Point p, CollisionWork& work) const;
  bool is_free(const Segment& s, CollisionWork& work) const;
  // The box met first: least entry parameter, ties to the least id.
  std::optional<Contact> first_contact(const Segment& s, CollisionWork& work) const;

 private:
  void file(std::uint32_t slot);
  void unfile(std::uint32_t slot);

  UniformGrid grid_;
  std::vector<IndexedBox> boxes_;
  std::vector<CellRange> filed_under_;  // per slot
  // Slots by cell; made at the first obstacle set, so that a checker of static obstacles
  // only, copied for each run, copies no cells.
  std::vector<std::vector<std::uint32_t>> cells_;
  std::unordered_map<ObstacleId, std::uint32_t> slot_of_;
};

}  // namespace replan::geometry
