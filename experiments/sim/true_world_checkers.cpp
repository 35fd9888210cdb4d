#include "experiments/sim/true_world_checkers.h"

#include "geometry/collision/map_collision_checker.h"

namespace replan::experiments {

const geometry::CollisionChecker& TrueWorldCheckers::for_half_size(double half_size) {
  if (const auto found = checkers_.find(half_size); found != checkers_.end()) return found->second;
  geometry::Map sized = world_;
  sized.robot_half_size = half_size;
  return checkers_.emplace(half_size, geometry::make_collision_checker(sized, geometry::HiddenObstacles::included))
      .first->second;
}

}  // namespace replan::experiments
