// Sanity checks of a scenario against its map, made when the scenario is read, before any
// run starts. Refused: a rectangle reaching outside the map's bounds, a dynamic environment
// without moving obstacles. Warned: a goal the robot cannot reach from its start among the
// static and hidden rectangles (decided exactly, free_space_connectivity.h), whose every
// run fails at the cutoff; a test may want that, a study hardly ever. A moving obstacle
// given on the robot is refused where the starts are placed (moving_obstacle_starts.h).
#pragma once

#include <optional>
#include <vector>

#include "experiments/scenario/scenario.h"
#include "experiments/scenario/scenario_keys.h"

namespace replan::experiments {

struct SanityReport {
  std::optional<ScenarioConflict> refusal;  // the first problem found, with the keys to blame
  std::vector<ScenarioConflict> warnings;
};

// Reads the scenario's map. A map that does not read, or a start or goal that is missing
// or in collision, is left to the run, which names it (a run's error is a row of runs.csv).
SanityReport check_scenario_sanity(const Scenario& scenario);

}  // namespace replan::experiments
