// What changed in the robot's knowledge since the planner's last call: the repair-based
// planners (DRRT, MP-RRT) invalidate only the parts of their trees these touch.
#pragma once

#include <vector>

#include "geometry/exact/primitives.h"
#include "geometry/maps/obstacle.h"

namespace replan::planners {

struct MovedObstacle {
  geometry::ObstacleId id = 0;
  geometry::Box before;  // footprints, not inflated
  geometry::Box after;
};

struct WorldChanges {
  std::vector<geometry::Obstacle> appeared;  // hidden obstacles sensed this tick
  std::vector<MovedObstacle> moved;          // moving obstacles, every tick
  bool empty() const { return appeared.empty() && moved.empty(); }
};

}  // namespace replan::planners
