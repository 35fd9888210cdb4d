// Where RRT planners draw their samples: uniformly over the robot's free bounds, or near a
// point (DRRT's regrowth around trimmed branches, ERRT's waypoints with jitter).
#pragma once

#include "geometry/base/random.h"
#include "geometry/collision/collision_checker.h"

namespace replan::planners {

// Uniform over the open box the robot's centre may occupy.
geometry::Point sample_uniform(const geometry::CollisionChecker& known, Random& random);
// Uniform over the square of half-side `radius` around `centre`, clipped to the free bounds.
geometry::Point sample_near(geometry::Point centre, double radius, const geometry::CollisionChecker& known,
                            Random& random);

}  // namespace replan::planners
