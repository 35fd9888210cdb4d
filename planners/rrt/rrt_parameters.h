// The parameter declarations that the single-tree RRT planners (rrt, rrrt, errt) share,
// so that each means the same, with the same default, in all of them.
#pragma once

#include "planners/core/planner_description.h"

namespace replan::planners {

ParameterDeclaration goal_bias_parameter();
ParameterDeclaration step_parameter();
ParameterDeclaration midpoint_rule_parameter();
ParameterDeclaration post_process_parameter();

}  // namespace replan::planners
