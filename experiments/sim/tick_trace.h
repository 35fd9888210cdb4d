// The per-tick trace of a run as CSV: tick,time,robot_x,robot_y,moved, then
// obs<id>_x,obs<id>_y for every moving obstacle, positions at the end of the tick. A comment
// line starting with # comes first and says the units and sizes, so the file explains itself.
//
// Within a tick the robot may turn, so before each tick's row come its turn points as
// comment lines `# piece,TICK,FRACTION,TIME,X,Y`: the robot is at (X, Y) at fraction
// FRACTION of tick TICK (simulated seconds TIME), having driven straight from the point
// before, the tick's start first; after the last it stands still to the tick's end. Being
// comments, they leave the rows a reader of positions at tick ends sees unchanged; with them
// the executed trajectory can be re-checked exactly (execution_check.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <vector>

#include "experiments/sim/robot_motion.h"
#include "experiments/sim/world.h"

namespace replan::experiments {

void write_trace_header(const World& world, std::ostream& out);
// The turn points of `motion`, tick `tick` that starts at `start_seconds`.
void write_trace_pieces(const RobotMotion& motion, std::uint64_t tick, double start_seconds, double tick_seconds,
                        std::ostream& out);
void write_trace_row(const World& world, std::uint64_t tick, bool moved, std::ostream& out);

// A trace read back: per tick the robot's motion and the moving obstacles' centres at its end.
struct TracedTick {
  std::uint64_t tick = 0;
  RobotMotion robot;  // from the tick's start; tick 0 holds only the start
  std::vector<geometry::Point> moving_centres;
};

// Throws std::runtime_error naming the file and line of a bad line (a wrong field count, a
// number that is not finite, ticks out of order, turn points that do not end where the tick
// row puts the robot), or the file when it can't be read or holds no tick 0.
std::vector<TracedTick> read_trace(const std::filesystem::path& file);

}  // namespace replan::experiments
