// What both lattice planners drive while their search is unfinished: the last path if it
// still runs free from where the robot is, else nothing (the robot waits).
#pragma once

#include "planners/core/path.h"
#include "planners/core/planning_context.h"

namespace replan::planners {

// One counted check per segment of `last`, stopping at the first blocked one.
Path last_free_path(const Path& last, const PlanningContext& context);

}  // namespace replan::planners
