#include "geometry/collision/map_collision_checker.h"

namespace replan::geometry {

CollisionChecker make_collision_checker(const Map& map, HiddenObstacles hidden) {
  return make_collision_checker(map, hidden, CollisionChecker::default_cell_size(map.bounds));
}

CollisionChecker make_collision_checker(const Map& map, HiddenObstacles hidden, double cell_size) {
  CollisionChecker checker(map.bounds, map.robot_half_size, cell_size);
  for (const Obstacle& obstacle : map.obstacles) {
    if (obstacle.kind == ObstacleKind::hidden && hidden == HiddenObstacles::excluded) continue;
    checker.add_static(obstacle);
  }
  return checker;
}

}  // namespace replan::geometry
