// Collision checkers of the true world (hidden obstacles included: moving obstacles meet
// them whether or not the robot has sensed them), one per square half-size, so that a
// square of any size is judged by the same exact configuration-space tests as the robot.
#pragma once

#include <map>

#include "geometry/collision/collision_checker.h"
#include "geometry/maps/map.h"

namespace replan::experiments {

class TrueWorldCheckers {
 public:
  explicit TrueWorldCheckers(const geometry::Map& world) : world_(world) {}

  // Built on first use for each half-size.
  const geometry::CollisionChecker& for_half_size(double half_size);

 private:
  geometry::Map world_;
  std::map<double, geometry::CollisionChecker> checkers_;
};

}  // namespace replan::experiments
