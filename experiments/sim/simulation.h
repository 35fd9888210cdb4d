// The closed loop of one run: each tick the planner plans with what the robot knows and
// its budget, the robot drives its step if the planner allows, the world moves on.
#pragma once

#include <ostream>
#include <vector>

#include "experiments/scenario/scenario.h"
#include "experiments/sim/run_picture.h"
#include "experiments/sim/run_record.h"
#include "experiments/sim/run_replay.h"
#include "planners/catalogue/planner_catalogue.h"

namespace replan::experiments {

// Optional by-products of a run.
struct RunOutputs {
  std::ostream* trace = nullptr;  // one CSV row a tick
  RunPicture* picture = nullptr;  // filled at the end; its map pointer stays valid with `map`
  geometry::Map* map = nullptr;   // receives the true map the picture draws
  // Work mode: what each plan() call spent of its budget (C.C. + N.N.), one a planning tick.
  std::vector<double>* tick_work = nullptr;
  RunReplay* replay = nullptr;  // filled tick by tick, for replay_page.h
};

// A run is determined by (scenario, planner, run index). Throws ScenarioError for a
// scenario that cannot be run (no start or goal, start inside an obstacle, a bad planner
// parameter).
RunRecord simulate_run(const Scenario& scenario, const planners::PlannerDescription& planner, int run,
                       const RunOutputs& outputs = {});

}  // namespace replan::experiments
