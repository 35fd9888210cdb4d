// A planned path: waypoints the robot follows in straight lines, the robot's position
// first. The run loop moves the robot along it; planners replace it.
#pragma once

#include <span>
#include <vector>

#include "geometry/collision/collision_checker.h"
#include "geometry/exact/primitives.h"

namespace replan::planners {

// The summed lengths of the polyline's segments, in order.
double polyline_length(std::span<const geometry::Point> points);

class Path {
 public:
  Path() = default;
  explicit Path(std::vector<geometry::Point> waypoints) : waypoints_(std::move(waypoints)) {}

  const std::vector<geometry::Point>& waypoints() const { return waypoints_; }
  bool empty() const { return waypoints_.empty(); }
  std::size_t size() const { return waypoints_.size(); }
  const geometry::Point& front() const { return waypoints_.front(); }
  const geometry::Point& back() const { return waypoints_.back(); }
  void clear() { waypoints_.clear(); }

  double length() const;
  // Moves the first waypoint `distance` along the path, dropping the waypoints passed,
  // and returns the polyline driven: the old first waypoint, the waypoints passed, the
  // new first waypoint. A path of one waypoint stays where it is.
  std::vector<geometry::Point> advance(double distance);
  // True if every segment is free for `checker` (one counted check per segment, stopping
  // at the first blocked one).
  bool is_free(const geometry::CollisionChecker& checker) const;

 private:
  std::vector<geometry::Point> waypoints_;
};

}  // namespace replan::planners
