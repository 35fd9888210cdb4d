// Re-checks an executed run from its trace alone, apart from the simulator's own contact
// accounting: the true world of (scenario, run) is rebuilt from the seed (the moving
// obstacles' motion depends on nothing the robot does), and every timed straight piece of
// the robot is tested exactly against every static obstacle (hidden ones included, so
// revealed ones too) by the exact swept test, the map's boundary by the certified checker,
// and every moving obstacle by the exact swept test over the piece's part of the tick.
//
// A contact is counted as the run record counts it: an obstacle touched in a tick begins a
// contact unless it was touched in the tick before too (the same contact, going on).
#pragma once

#include <optional>
#include <vector>

#include "experiments/scenario/scenario.h"
#include "experiments/sim/tick_trace.h"
#include "geometry/exact/primitives.h"

namespace replan::experiments {

struct ExecutionContact {
  double time = 0;  // simulated seconds of the first touch
  geometry::ObstacleId obstacle = 0;
  bool moving = false;
  std::optional<double> depth;  // penetration depth of the touching piece, static obstacles only
};

// In time order, ties by id. Throws std::runtime_error when the trace does not belong to the
// run: another start, tick length or obstacle count, or moving obstacles not where the run's
// world puts them.
std::vector<ExecutionContact> check_execution(const Scenario& scenario, int run, const std::vector<TracedTick>& trace);

}  // namespace replan::experiments
