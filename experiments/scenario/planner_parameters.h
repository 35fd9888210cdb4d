// A scenario's [planners.NAME] settings checked against the planner's declarations.
#pragma once

#include "experiments/scenario/scenario.h"
#include "planners/catalogue/planner_catalogue.h"

namespace replan::experiments {

// Every declared parameter, the scenario's value where it gives one, else the default.
// Throws ScenarioError naming the scenario file and the setting's line for an unknown
// name, a value of the wrong type, or one outside the declared range.
planners::ParameterValues resolve_planner_parameters(const Scenario& scenario,
                                                     const planners::PlannerDescription& planner);

// Throws ScenarioError if a [planners.NAME] table names no registered planner.
void check_planner_names(const Scenario& scenario);

}  // namespace replan::experiments
