// The robot's motion over one tick: it drives a polyline at constant speed (a tick's step
// may turn at waypoints), then stands still for what is left of the tick.
#pragma once

#include <vector>

#include "geometry/exact/primitives.h"

namespace replan::experiments {

struct RobotMotion {
  std::vector<geometry::Point> points;  // the first is where the robot starts the tick
  std::vector<double> times;            // tick fractions at which it is at points[i]; 0 first

  // Every straight piece of the tick, the final standstill included, in order.
  struct Piece {
    geometry::Segment motion;
    double start_time;  // tick fractions
    double end_time;
  };
  std::vector<Piece> pieces() const;
  geometry::Point end() const { return points.back(); }
};

// `polyline` driven at `step_length` per tick; a single point stands still all tick.
RobotMotion drive(const std::vector<geometry::Point>& polyline, double step_length);

}  // namespace replan::experiments
