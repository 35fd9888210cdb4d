// The two machines a scenario can plan on, each a named preset of a few keys.
//
// "today" is Scenario{}'s defaults: one work unit per collision check and per look-up,
// 2,000 a tick, the robot at 150 units/s. On it the budget never binds.
//
// "thesis" emulates the machine of Barriga's 2009 thesis, on which planning ran out of
// time: a check costs the grid cells it walks and the rectangles it tests, a look-up the
// points it visits, in microseconds of that machine fitted to the thesis's C.C., N.N. and
// times (tables 4.1 to 4.5; experiments/report/thesis_cost_fit.h, whose report step
// thesis-cost-fit.md re-derives them from a run of today's preset), and a tick of 50 ms
// buys 50,000 of them. The robot drives at 165 units/s, so that no mean time of the thesis
// is faster than our shortest path allows: map 1's (at most 931.7 units, data/maps/README.md)
// at the thesis's fastest mean, 5.7 s (multi-stage, 10 moving obstacles, figure 4.6), needs
// 163.5 units/s; every other table and map needs less (map 2: 954.4 units in 8.05 s, 118.6).
#pragma once

#include "experiments/scenario/scenario.h"

namespace replan::experiments {

// Sets the preset's keys (robot_speed, work_per_tick, work weights) and `conditions`.
void apply_conditions(Scenario& scenario, Conditions conditions);

}  // namespace replan::experiments
