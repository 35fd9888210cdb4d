#include "planners/core/waypoint_cache.h"

namespace replan::planners {

void WaypointCache::add_plan(const std::vector<geometry::Point>& waypoints, Random& random) {
  if (capacity_ == 0) return;
  for (const geometry::Point waypoint : waypoints) {
    if (waypoints_.size() < capacity_) {
      waypoints_.push_back(waypoint);
    } else {
      waypoints_[random.below(capacity_)] = waypoint;
    }
  }
}

std::optional<geometry::Point> WaypointCache::sample(Random& random) const {
  if (waypoints_.empty()) return std::nullopt;
  return waypoints_[random.below(waypoints_.size())];
}

}  // namespace replan::planners
