// The certified segment-against-box test, inline for the hot loops of geometry/*.cpp.
// Include only from geometry/*.cpp (it names CGAL through kernel.h).
#pragma once

#include <CGAL/enum.h>

#include "geometry/exact/box_ops.h"
#include "geometry/exact/kernel.h"

namespace replan::geometry::exact {

// True iff the closed segment meets the closed box (touching an edge or a corner counts).
// Separating axes: the box's two axes are double comparisons, which are exact; the
// segment's normal is decided by two CGAL orientation predicates (exact, filtered) on
// the two box corners extreme along that normal. A zero-length segment has no normal
// and is decided by the axes alone, which is the point-in-box test.
inline bool segment_meets_box(const Segment& s, const Box& b) {
  const Box sb = bounding_box(s);
  if (!overlaps(sb, b)) return false;
  if (s.source == s.target) return true;
  // Comparing coordinates gives the direction's signs exactly; with a zero component
  // either pair of corners is extreme.
  const bool same_signs = (s.target.x >= s.source.x) == (s.target.y >= s.source.y);
  const Point corner_a = same_signs ? Point{b.min.x, b.max.y} : Point{b.min.x, b.min.y};
  const Point corner_b = same_signs ? Point{b.max.x, b.min.y} : Point{b.max.x, b.max.y};
  const auto p = kernel::to_cgal(s.source);
  const auto q = kernel::to_cgal(s.target);
  const CGAL::Orientation side_a = CGAL::orientation(p, q, kernel::to_cgal(corner_a));
  if (side_a == CGAL::COLLINEAR) return true;
  return CGAL::orientation(p, q, kernel::to_cgal(corner_b)) != side_a;
}

}  // namespace replan::geometry::exact
