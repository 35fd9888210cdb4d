// The one parameter both lattice planners share, declared once.
#pragma once

#include "planners/core/parameter_table.h"

namespace replan::planners {

// The lattice's spacing in map units, for a Settings struct with a `cell_size` field.
template <typename Settings>
typename ParameterTable<Settings>::Entry cell_size_parameter() {
  return ParameterTable<Settings>::number(
      "cell_size", 1, 100, [](auto& s) -> auto& { return s.cell_size; },
      "spacing of the 8-connected lattice in map units: 10, the robot's width on the thesis's maps (81 x 61 "
      "points); at 20 the lattice misses doors of map 1 (the navigator reached the goal from 74 of 100 random free "
      "starts), at 5 dstar-lite spent twice the C.C. on dynamic map 1 and thirteen times on dynamic map 2 (10 runs)");
}

}  // namespace replan::planners
