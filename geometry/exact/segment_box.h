// Segment-against-box questions for code outside the hot loops (tests, tools, the world).
#pragma once

#include "geometry/exact/primitives.h"

namespace replan::geometry {

// Exact: true iff the closed segment meets the closed box (a touch counts).
bool do_intersect(const Segment& segment, const Box& box);

// The parameter t in [0, 1] where the segment first enters the box, for a segment known
// to meet it. A construction in doubles (Liang-Barsky clipping): the point it gives is
// within rounding of the true entry point, and is never used to decide freedom.
double entry_parameter(const Segment& segment, const Box& box);

// The parameter t in [0, 1] where the segment leaves the box, for a segment that meets it
// or starts inside (0 when it only touches where it starts). Liang-Barsky clipping in
// doubles, rounded: it tells where a walk along the segment may resume, never freedom.
double exit_parameter(const Segment& segment, const Box& box);

inline Point point_at(const Segment& s, double t) {
  return {s.source.x + t * (s.target.x - s.source.x), s.source.y + t * (s.target.y - s.source.y)};
}

}  // namespace replan::geometry
