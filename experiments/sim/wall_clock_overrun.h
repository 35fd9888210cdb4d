// What a plan that took real time costs the robot in wall-clock mode. A tick is
// `tick_seconds` of simulated time; a plan ready within it (its whole length included)
// lets the robot move in that tick, as in work mode. A plan that spans n > 1 ticks keeps
// the robot still for n - 1 of them: the tick it started in and n - 2 after it, after
// which the planner is asked again.
#pragma once

#include <cstdint>

namespace replan::experiments {

struct OverrunStall {
  bool moves_this_tick = true;
  std::uint64_t further_ticks = 0;  // ticks after this one the robot waits without planning
};

// `planning_seconds` >= 0 and `tick_seconds` > 0, both finite.
OverrunStall stall_after_planning(double planning_seconds, double tick_seconds);

}  // namespace replan::experiments
