#include "experiments/sim/wall_clock_overrun.h"

#include <cmath>

namespace replan::experiments {

OverrunStall stall_after_planning(double planning_seconds, double tick_seconds) {
  const double ticks_spanned = std::ceil(planning_seconds / tick_seconds);
  if (ticks_spanned <= 1) return {};
  return {false, static_cast<std::uint64_t>(ticks_spanned) - 2};
}

}  // namespace replan::experiments
