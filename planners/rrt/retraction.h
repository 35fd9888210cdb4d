// Zhang & Manocha's retraction (thesis §2.2, Optimize(q_r, q_n)) for one axis-aligned box:
// when the motion from the tree towards a sample meets an obstacle, the configurations to
// extend towards instead lie on that obstacle's boundary, from the contact to the boundary
// point closest to the sample.
//
// The paper retracts iteratively, by optimisation, because its C-obstacles have no closed
// form, and returns a set S of configurations that the tree is then extended towards. Our
// C-obstacles are boxes (obstacles inflated by the robot's half-size), for which the
// optimisation is exact and ends at once: the boundary point closest to a sample inside
// the box is its projection on the nearest face, and to a sample outside, its clamp onto
// the box; sliding there from the contact along the boundary passes at most the box's
// corners. S is those corners, in order, then that point, each just outside the closed
// box.
#pragma once

#include <vector>

#include "geometry/exact/primitives.h"

namespace replan::planners {

// Points are placed this fraction of their coordinate (at least this many map units)
// outside the closed box: millions of ulps, so that the rounding of later constructions
// cannot put them back on the boundary, yet far below any feature of a map.
inline constexpr double retraction_margin = 0x1p-30;

// S for a motion that met `box` (inflated) at `contact` on its way towards `sample`: the
// shorter way round, empty if every way needs a point outside `free_bounds` (the open box
// where the robot's centre may be).
std::vector<geometry::Point> retraction_path(const geometry::Box& box, geometry::Point contact, geometry::Point sample,
                                             const geometry::Box& free_bounds);

}  // namespace replan::planners
