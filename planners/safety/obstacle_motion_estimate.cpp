#include "planners/safety/obstacle_motion_estimate.h"

#include <algorithm>
#include <cmath>

namespace replan::planners {

void ObstacleMotionEstimate::observe(const geometry::MovingObstacleSet& sensed, double now) {
  const double interval = now - previous_time_;
  const bool seen_before = !previous_.empty() && interval > 0;
  if (seen_before && (tick_ == 0 || interval < tick_)) tick_ = interval;
  obstacles_.clear();
  std::map<geometry::ObstacleId, geometry::Box> current;
  for (const geometry::IndexedBox& obstacle : sensed.boxes()) {
    SensedObstacle estimate{obstacle.id, obstacle.box, {0, 0}, std::nullopt};
    const auto before = previous_.find(obstacle.id);
    if (seen_before && before != previous_.end()) {
      const double ticks = interval == tick_ ? 1 : interval / tick_;
      estimate.per_tick = {(obstacle.box.min.x - before->second.min.x) / ticks,
                           (obstacle.box.min.y - before->second.min.y) / ticks};
      const double speed = std::hypot(estimate.per_tick.x, estimate.per_tick.y);
      if (speed > 0) {
        double& fastest = speeds_[obstacle.id];
        fastest = std::max(fastest, speed);
      }
    }
    if (const auto known = speeds_.find(obstacle.id); known != speeds_.end()) estimate.speed_per_tick = known->second;
    obstacles_.push_back(estimate);
    current.emplace(obstacle.id, obstacle.box);
  }
  previous_ = std::move(current);
  previous_time_ = now;
}

}  // namespace replan::planners
