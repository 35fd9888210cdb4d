#include "planners/safety/obstacle_motion_estimate.h"

namespace replan::planners {

void ObstacleMotionEstimate::observe(const geometry::MovingObstacleSet& sensed, double now) {
  const double interval = now - previous_time_;
  const bool seen_before = !previous_.empty() && interval > 0;
  if (seen_before && (tick_ == 0 || interval < tick_)) tick_ = interval;
  obstacles_.clear();
  std::map<geometry::ObstacleId, geometry::Box> current;
  for (const geometry::IndexedBox& obstacle : sensed.boxes()) {
    SensedObstacle estimate{obstacle.id, obstacle.box, {0, 0}};
    const auto before = previous_.find(obstacle.id);
    if (seen_before && before != previous_.end()) {
      const double ticks = interval == tick_ ? 1 : interval / tick_;
      estimate.per_tick = {(obstacle.box.min.x - before->second.min.x) / ticks,
                           (obstacle.box.min.y - before->second.min.y) / ticks};
    }
    obstacles_.push_back(estimate);
    current.emplace(obstacle.id, obstacle.box);
  }
  previous_ = std::move(current);
  previous_time_ = now;
}

}  // namespace replan::planners
