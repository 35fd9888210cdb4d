// What decides a cell's rows apart from the scenario's name: run i of two (scenario,
// planner) cells of the same identity gives the same record, so an experiment runs it once
// and writes its row under each name (the sweep's 30-obstacle scenario is the dynamic
// setting of map 1, say).
#pragma once

#include <string>

#include "experiments/scenario/scenario.h"
#include "planners/core/planner_description.h"

namespace replan::experiments {

// The identity of the cell (scenario, planner): runs of the same index in two cells of one
// identity are the same run. The planner's name, every scenario key but `name` and `runs`
// (run i is the same whatever the count), the map and the moving obstacles' positions by
// where they are and what they hold (input_fingerprint.h), and the planner's parameters as
// the scenario sets them, defaults filled in. Parameters that cannot be resolved give the
// cell an identity of its own, so its runs are never merged with another's.
std::string cell_identity(const Scenario& scenario, const planners::PlannerDescription& planner);

}  // namespace replan::experiments
