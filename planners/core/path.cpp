#include "planners/core/path.h"

namespace replan::planners {

double polyline_length(std::span<const geometry::Point> points) {
  double total = 0;
  for (std::size_t i = 1; i < points.size(); ++i) total += distance(points[i - 1], points[i]);
  return total;
}

double Path::length() const { return polyline_length(waypoints_); }

std::vector<geometry::Point> Path::advance(double remaining) {
  if (waypoints_.empty()) return {};
  std::vector<geometry::Point> driven{waypoints_.front()};
  while (waypoints_.size() > 1) {
    const geometry::Point from = waypoints_[0];
    const geometry::Point to = waypoints_[1];
    const double leg = distance(from, to);
    if (leg <= remaining) {
      // Land exactly on the waypoint, so that reaching the goal is an exact equality.
      remaining -= leg;
      waypoints_.erase(waypoints_.begin());
      driven.push_back(to);
      continue;
    }
    const double fraction = remaining / leg;
    waypoints_[0] = {from.x + fraction * (to.x - from.x), from.y + fraction * (to.y - from.y)};
    driven.push_back(waypoints_[0]);
    break;
  }
  return driven;
}

bool Path::is_free(const geometry::CollisionChecker& checker) const {
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    if (!checker.is_free(geometry::Segment{waypoints_[i - 1], waypoints_[i]})) return false;
  }
  return true;
}

}  // namespace replan::planners
