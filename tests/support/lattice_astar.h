// A* (Hart, Nilsson & Raphael 1968) from scratch on a fresh lattice: every edge certified
// anew, nothing repaired, the oracle the D* Lite test compares each repair with.
#pragma once

#include "geometry/collision/collision_checker.h"
#include "planners/lattice/lattice.h"

namespace replan::testing {

// The least cost from `robot` to `goal` on the lattice of `cell_size` over the checker's
// map bounds, edges certified against static and moving obstacles; infinite if none.
double lattice_astar_cost(const geometry::CollisionChecker& known, double cell_size, geometry::Point robot,
                          geometry::Point goal);

}  // namespace replan::testing
