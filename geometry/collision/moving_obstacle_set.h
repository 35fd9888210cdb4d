// The few obstacles whose positions change every tick, kept apart from the static index
// so that moving one costs a store, not an index update. Tens of boxes: a linear scan
// with an exact bounding-box reject beats any structure here.
#pragma once

#include <optional>
#include <vector>

#include "geometry/collision/static_obstacle_index.h"
#include "geometry/exact/contact.h"

namespace replan::geometry {

class MovingObstacleSet {
 public:
  // Inserts the obstacle, or moves it if the id is already present.
  void set(ObstacleId id, const Box& box);
  void erase(ObstacleId id);
  const std::vector<IndexedBox>& boxes() const { return boxes_; }

  bool is_free(Point p) const;
  bool is_free(const Segment& s) const;
  std::optional<Contact> first_contact(const Segment& s) const;

 private:
  std::vector<IndexedBox> boxes_;
};

}  // namespace replan::geometry
