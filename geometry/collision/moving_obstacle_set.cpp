#include "geometry/collision/moving_obstacle_set.h"

#include <algorithm>
#include <stdexcept>

#include "geometry/exact/exact_segment_box.h"
#include "geometry/exact/segment_box.h"

namespace replan::geometry {

void MovingObstacleSet::set(ObstacleId id, const Box& box) {
  const auto found = std::find_if(boxes_.begin(), boxes_.end(), [id](const IndexedBox& b) { return b.id == id; });
  if (found == boxes_.end()) {
    boxes_.push_back({box, id});
  } else {
    found->box = box;
  }
}

void MovingObstacleSet::erase(ObstacleId id) {
  const auto found = std::find_if(boxes_.begin(), boxes_.end(), [id](const IndexedBox& b) { return b.id == id; });
  if (found == boxes_.end()) throw std::invalid_argument("MovingObstacleSet::erase: no such obstacle");
  boxes_.erase(found);
}

bool MovingObstacleSet::is_free(Point p) const {
  return std::none_of(boxes_.begin(), boxes_.end(), [p](const IndexedBox& b) { return contains(b.box, p); });
}

bool MovingObstacleSet::is_free(const Segment& s) const {
  return std::none_of(boxes_.begin(), boxes_.end(),
                      [&s](const IndexedBox& b) { return exact::segment_meets_box(s, b.box); });
}

std::optional<Contact> MovingObstacleSet::first_contact(const Segment& s) const {
  std::optional<Contact> first;
  for (const IndexedBox& b : boxes_) {
    if (!exact::segment_meets_box(s, b.box)) continue;
    const double t = entry_parameter(s, b.box);
    keep_first(first, {b.id, t, point_at(s, t)});
  }
  return first;
}

}  // namespace replan::geometry
