#include "experiments/sim/robot_motion.h"

#include <algorithm>

namespace replan::experiments {

std::vector<RobotMotion::Piece> RobotMotion::pieces() const {
  std::vector<Piece> result;
  for (std::size_t i = 1; i < points.size(); ++i)
    result.push_back({{points[i - 1], points[i]}, times[i - 1], times[i]});
  if (times.back() < 1) result.push_back({{points.back(), points.back()}, times.back(), 1});
  return result;
}

RobotMotion drive(const std::vector<geometry::Point>& polyline, double step_length) {
  RobotMotion motion{{polyline.front()}, {0}};
  double driven = 0;
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    driven += geometry::distance(polyline[i - 1], polyline[i]);
    motion.points.push_back(polyline[i]);
    // Rounding must not push a time past the tick's end.
    motion.times.push_back(std::min(1.0, driven / step_length));
  }
  return motion;
}

}  // namespace replan::experiments
