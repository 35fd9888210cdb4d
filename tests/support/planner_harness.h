// Runs a planner on a fixed problem, the robot held at the start, until it offers a path
// to the goal or its budget runs out; the path is then re-checked by the exact oracle.
// The acceptance test for every planner: on both thesis maps with the moving
// obstacles off, a certified free path in at least 97 of 100 seeded runs.
#pragma once

#include <cstdint>
#include <string>

#include "planners/catalogue/planner_catalogue.h"

namespace replan::testing {

struct HarnessResult {
  int runs = 0;
  int certified = 0;    // offered a path from start to goal that the exact oracle finds free
  int uncertified = 0;  // offered a path to the goal the oracle finds blocked: must stay 0
};

// `map` is relative to the source root; `ticks` calls of plan() with `work_per_tick`.
HarnessResult plan_on_static_map(const planners::PlannerDescription& planner, const std::string& map, int runs,
                                 int ticks = 100, double work_per_tick = 2000,
                                 const planners::ParameterValues& overrides = {});

}  // namespace replan::testing
