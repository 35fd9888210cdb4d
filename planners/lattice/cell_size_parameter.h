// The one parameter both lattice planners share, declared once.
#pragma once

#include "planners/core/parameter_table.h"

namespace replan::planners {

// The lattice's spacing in map units, for a Settings struct with a `cell_size` field.
template <typename Settings>
typename ParameterTable<Settings>::Entry cell_size_parameter() {
  return ParameterTable<Settings>::number(
      "cell_size", 1, 100, [](auto& s) -> auto& { return s.cell_size; },
      "spacing of the 8-connected lattice in map units: 10, the robot's width on the thesis's maps, fine enough "
      "that every door and gap of both maps has lattice points through it, while map 1 needs only 81 x 61 points");
}

}  // namespace replan::planners
