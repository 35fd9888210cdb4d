// A planning problem's static part: the map's bounds, its rectangles, start, goal and
// the robot's half-size. Moving obstacles are the world's business, not the map's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geometry/maps/obstacle.h"

namespace replan::geometry {

struct Map {
  Box bounds;                       // [0, width] x [0, height]
  std::vector<Obstacle> obstacles;  // static and hidden rectangles, id == index
  std::optional<Point> start;
  std::optional<Point> goal;
  double robot_half_size = 0;  // the robot is the square [-r, r]^2 around its position
  std::string source;          // where it was read from, for messages
};

}  // namespace replan::geometry
