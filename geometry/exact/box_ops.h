// Exact operations on closed axis-aligned boxes. Comparisons of doubles are exact, so
// these need no predicate; the only rounding is in inflate(), which rounds outward.
#pragma once

#include "geometry/exact/primitives.h"

namespace replan::geometry {

// Closed containment: a point on the boundary is inside.
inline bool contains(const Box& box, Point p) {
  return box.min.x <= p.x && p.x <= box.max.x && box.min.y <= p.y && p.y <= box.max.y;
}

// Closed overlap: boxes that share only an edge or a corner overlap.
inline bool overlaps(const Box& a, const Box& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

inline Box bounding_box(const Segment& s) {
  return {{s.source.x < s.target.x ? s.source.x : s.target.x, s.source.y < s.target.y ? s.source.y : s.target.y},
          {s.source.x < s.target.x ? s.target.x : s.source.x, s.source.y < s.target.y ? s.target.y : s.source.y}};
}

// a - b and a + b rounded towards -infinity / +infinity. Exact whenever the exact
// result is a double (integer map coordinates and half-sizes, for instance).
double subtract_rounding_down(double a, double b);
double add_rounding_up(double a, double b);

// The Minkowski sum of the box with the square [-r, r]^2: the configuration-space
// obstacle of a translating square robot of half-size r. Exact when the sums are
// representable; otherwise one ulp larger, so it never reports free what is blocked.
Box inflate(const Box& box, double half_size);

// The box shrunk by r on every side, rounded inward: where a square robot of half-size r
// stays inside `box`. Used for the map's bounds.
Box deflate(const Box& box, double half_size);

}  // namespace replan::geometry
