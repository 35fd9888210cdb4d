// The thesis's postProcess (algorithm 3.6), the greedy shortcut every planner may use:
// walking from the robot, drop path[i + 1] whenever path[i] to path[i + 2] is free.
#pragma once

#include "geometry/collision/collision_checker.h"
#include "planners/core/path.h"

namespace replan::planners {

// One counted check per pair tried. The first and last points always stay.
Path post_process(const Path& path, const geometry::CollisionChecker& known,
                  geometry::ObstacleScope scope = geometry::ObstacleScope::static_and_moving);

}  // namespace replan::planners
