#include "experiments/sim/true_world_checkers.h"

#include "experiments/sim/true_world_setup.h"

namespace replan::experiments {

const geometry::CollisionChecker& TrueWorldCheckers::for_half_size(double half_size) {
  if (const auto found = checkers_.find(half_size); found != checkers_.end()) return found->second;
  return checkers_.emplace(half_size, load_collision_checker(world_, half_size, geometry::HiddenObstacles::included))
      .first->second;
}

}  // namespace replan::experiments
