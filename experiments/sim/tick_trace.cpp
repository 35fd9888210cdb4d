#include "experiments/sim/tick_trace.h"

#include "geometry/base/number_text.h"

namespace replan::experiments {

void write_trace_header(const World& world, std::ostream& out) {
  out << "# tick: 0 before the first; time: simulated seconds at the end of the tick; robot_x, robot_y: the "
         "robot's centre in map units (y down), a square of half-size "
      << number_text(world.map().robot_half_size)
      << "; moved: 1 if it moved in the tick; obs<id>_x, obs<id>_y: the centre of moving obstacle <id>, a square "
         "of half-size "
      << number_text(world.moving_half_size()) << ". Obstacle ids are one numbering: the map's "
      << world.map().obstacles.size() << " rectangles are 0.." << world.map().obstacles.size()
      << "-1, so moving ones start at " << world.map().obstacles.size()
      << ". Lines starting with # are comments (pandas: comment='#').\n";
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
