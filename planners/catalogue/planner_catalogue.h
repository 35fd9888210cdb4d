// Every planner by name, with its declared parameters: the command line, the scenario
// checker and the reports all read this one list, so a planner is added in one place.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "planners/core/planner_description.h"

namespace replan::planners {

const std::vector<PlannerDescription>& planner_catalogue();
// nullptr if no planner has that name, the catalogue's or a loaded plugin's
// (plugin_loader.h). OMPL's planners are named ompl:<Name>; for an ompl: name OMPL does
// not offer, or any when replan was built without OMPL, throws std::invalid_argument
// saying so. NAME+vo is NAME behind the velocity-obstacle layer (planners/safety/), for
// any NAME it finds.
const PlannerDescription* find_planner(std::string_view name);

// Every name find_planner() accepts: the catalogue's, OMPL's when replan has it, then the
// plugins'; not the NAME+vo of each.
std::vector<std::string> planner_names();

}  // namespace replan::planners
