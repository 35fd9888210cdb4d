// The certified segment-against-box test, inline for the hot loops of geometry/*.cpp.
// Include only from geometry/*.cpp (it names CGAL through kernel.h).
#pragma once

#include <CGAL/enum.h>

#include <cmath>

#include "geometry/exact/box_ops.h"
#include "geometry/exact/kernel.h"

namespace replan::geometry::exact {

// The exact orientation of r relative to the line from p to q. The determinant in doubles
// decides whenever it is farther from zero than Shewchuk's bound on its rounding error
// (1997, ccwerrboundA: (3 + 16u)u times the sum of the products' magnitudes, the
// differences' rounding included), which is almost always and costs a few multiplies.
// Otherwise CGAL's exact predicate decides: near-collinear cases; magnitudes below 2^-900,
// where a subnormal product could err by more than the bound's slack; and overflow or NaN,
// which fail the comparisons.
inline CGAL::Orientation orientation(Point p, Point q, Point r) {
  const double left = (q.x - p.x) * (r.y - p.y);
  const double right = (q.y - p.y) * (r.x - p.x);
  const double determinant = left - right;
  const double magnitude = std::abs(left) + std::abs(right);
  constexpr double unit_roundoff = 0x1p-53;
  constexpr double error_factor = (3 + 16 * unit_roundoff) * unit_roundoff;
  if (magnitude >= 0x1p-900) {
    const double error_bound = error_factor * magnitude;
    if (determinant > error_bound) return CGAL::LEFT_TURN;
    if (-determinant > error_bound) return CGAL::RIGHT_TURN;
  }
  return CGAL::orientation(kernel::to_cgal(p), kernel::to_cgal(q), kernel::to_cgal(r));
}

// True iff the closed segment meets the closed box (touching an edge or a corner counts).
// Separating axes: the box's two axes are double comparisons, which are exact; the
// segment's normal is decided by two exact orientation predicates on the two box corners
// extreme along that normal. A zero-length segment has no normal and is decided by the
// axes alone, which is the point-in-box test.
inline bool segment_meets_box(const Segment& s, const Box& b) {
  const Box sb = bounding_box(s);
  if (!overlaps(sb, b)) return false;
  if (s.source == s.target) return true;
  // Comparing coordinates gives the direction's signs exactly; with a zero component
  // either pair of corners is extreme.
  const bool same_signs = (s.target.x >= s.source.x) == (s.target.y >= s.source.y);
  const Point corner_a = same_signs ? Point{b.min.x, b.max.y} : Point{b.min.x, b.min.y};
  const Point corner_b = same_signs ? Point{b.max.x, b.min.y} : Point{b.max.x, b.max.y};
  const CGAL::Orientation side_a = orientation(s.source, s.target, corner_a);
  if (side_a == CGAL::COLLINEAR) return true;
  return orientation(s.source, s.target, corner_b) != side_a;
}

}  // namespace replan::geometry::exact
