// The per-tick trace of a run as CSV: tick,time,robot_x,robot_y,moved, then
// obs<id>_x,obs<id>_y for every moving obstacle, positions at the end of the tick. A comment
// line starting with # comes first and says the units and sizes, so the file explains itself.
#pragma once

#include <ostream>

#include "experiments/sim/world.h"

namespace replan::experiments {

void write_trace_header(const World& world, std::ostream& out);
void write_trace_row(const World& world, std::uint64_t tick, bool moved, std::ostream& out);

}  // namespace replan::experiments
