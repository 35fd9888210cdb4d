#include "experiments/sim/tick_trace.h"

#include "geometry/base/number_text.h"

namespace replan::experiments {

void write_trace_header(const World& world, std::ostream& out) {
  out << "tick,time,robot_x,robot_y,moved";
  for (std::size_t i = 0; i < world.moving_count(); ++i) {
    out << ",obs" << world.moving_id(i) << "_x,obs" << world.moving_id(i) << "_y";
  }
  out << '\n';
}

void write_trace_row(const World& world, std::uint64_t tick, bool moved, std::ostream& out) {
  out << tick << ',' << number_text(world.now()) << ',' << number_text(world.robot().x) << ','
      << number_text(world.robot().y) << ',' << (moved ? 1 : 0);
  for (std::size_t i = 0; i < world.moving_count(); ++i) {
    out << ',' << number_text(world.moving_centre(i).x) << ',' << number_text(world.moving_centre(i).y);
  }
  out << '\n';
}

}  // namespace replan::experiments
