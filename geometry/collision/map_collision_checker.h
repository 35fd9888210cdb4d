// A collision checker loaded with a map's obstacles.
#pragma once

#include "geometry/collision/collision_checker.h"
#include "geometry/maps/map.h"

namespace replan::geometry {

enum class HiddenObstacles {
  included,  // the true world
  excluded,  // what a robot knows before sensing anything
};

CollisionChecker make_collision_checker(const Map& map, HiddenObstacles hidden);
CollisionChecker make_collision_checker(const Map& map, HiddenObstacles hidden, double cell_size);

}  // namespace replan::geometry
