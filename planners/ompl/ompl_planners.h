// OMPL's geometric planners by name, ompl:<Name> (ompl:RRTConnect, ompl:PRM, ...): their
// parameters are OMPL's own (its ParamSet names and suggested ranges) plus
// motion_validation = "certified" | "ompl-default".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "planners/core/planner_description.h"

namespace replan::planners {

// `name` is "ompl:<Name>". The description lives as long as the program. Throws
// std::invalid_argument, listing the planners offered, if OMPL has none of that name here.
const PlannerDescription& ompl_planner(std::string_view name);

// Every ompl:<Name> offered, in OMPL's order of families.
std::vector<std::string> ompl_planner_names();

}  // namespace replan::planners
