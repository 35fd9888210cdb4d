// An obstacle of the world: an axis-aligned rectangle with an identity and a kind.
#pragma once

#include <string_view>

#include "geometry/exact/primitives.h"

namespace replan::geometry {

enum class ObstacleKind {
  static_obstacle,  // known from the start, never moves
  moving,           // always visible at its current position, moves every tick
  hidden,           // static, but invisible to the robot until sensed
};

std::string_view to_string(ObstacleKind kind);

struct Obstacle {
  ObstacleId id = 0;
  Box box;
  ObstacleKind kind = ObstacleKind::static_obstacle;
  friend bool operator==(const Obstacle&, const Obstacle&) = default;
};

}  // namespace replan::geometry
