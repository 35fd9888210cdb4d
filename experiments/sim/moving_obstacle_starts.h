// Where the moving obstacles start: the given squares (a figure's positions) first, then
// squares at random free places until there are as many as the scenario asks for.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "experiments/sim/square.h"
#include "geometry/base/random.h"
#include "geometry/maps/map.h"

namespace replan::experiments {

struct StartPlacement {
  std::size_t count = 0;  // given squares beyond it are dropped
  double half_size = 0;   // of the squares drawn
  Square robot;           // the robot at its start
  // Drawn squares keep more than this gap (in x or y) from the robot's square, so that
  // no run starts in contact.
  double robot_clearance = 0;
  // Where each given square was written ("file:line"), for messages; may be shorter.
  std::vector<std::string> given_origins;
};

// Given squares that touch an obstacle of the true world (hidden ones included) or its
// bounds are moved to the nearest free centre on a quarter-unit lattice, a quarter of a
// figure's pixel, within their half-size (searched at most 64 units away); beyond that a
// square is misplaced and std::invalid_argument is thrown, as it is for a given square on
// the robot's. Drawn squares are uniform over the free places; the
// result is a function of the arguments and the state of `random`.
std::vector<Square> complete_starts(const geometry::Map& world, std::vector<Square> given,
                                    const StartPlacement& placement, Random& random);

}  // namespace replan::experiments
