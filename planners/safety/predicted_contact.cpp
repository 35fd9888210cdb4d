#include "planners/safety/predicted_contact.h"

#include <algorithm>

#include "geometry/exact/swept_contact.h"

namespace replan::planners {
namespace {

geometry::Box bounding_box(const std::vector<geometry::Point>& points) {
  geometry::Box box{points.front(), points.front()};
  for (const geometry::Point& p : points) {
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y)};
  }
  return box;
}

// A quick reject only: the obstacle's swept box grown by the margin and one unit more, far
// above the rounding of the sums, so that a rejected obstacle cannot touch.
bool may_meet(const geometry::Box& robot, const geometry::Box& start, geometry::Point displacement, double margin) {
  const double grow = margin + 1;
  const double min_x = start.min.x + std::min(0.0, displacement.x) - grow;
  const double max_x = start.max.x + std::max(0.0, displacement.x) + grow;
  const double min_y = start.min.y + std::min(0.0, displacement.y) - grow;
  const double max_y = start.max.y + std::max(0.0, displacement.y) + grow;
  return robot.min.x <= max_x && min_x <= robot.max.x && robot.min.y <= max_y && min_y <= robot.max.y;
}

}  // namespace

std::optional<double> earliest_predicted_contact(const TimedPolyline& robot,
                                                 const std::vector<SensedObstacle>& obstacles, double horizon_ticks,
                                                 double margin) {
  const geometry::Box reach = bounding_box(robot.points);
  std::optional<double> earliest;
  for (const SensedObstacle& obstacle : obstacles) {
    const geometry::MovingBox motion{obstacle.box,
                                     {obstacle.per_tick.x * horizon_ticks, obstacle.per_tick.y * horizon_ticks}};
    if (!may_meet(reach, motion.start, motion.displacement, margin)) continue;
    for (std::size_t i = 0; i < robot.points.size(); ++i) {
      const bool last = i + 1 == robot.points.size();
      const double start = robot.times[i];
      const double end = last ? 1.0 : robot.times[i + 1];
      if (earliest && *earliest <= start) break;  // nothing later can come first
      if (last && start >= 1) break;
      const geometry::Segment piece{robot.points[i], last ? robot.points[i] : robot.points[i + 1]};
      if (const auto hit = geometry::swept_contact(piece, margin, motion, {start, end})) {
        const double time = start + hit->parameter * (end - start);
        if (!earliest || time < *earliest) earliest = time;
        break;
      }
    }
  }
  return earliest;
}

}  // namespace replan::planners
