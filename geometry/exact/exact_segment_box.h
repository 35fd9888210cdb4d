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

// segment_meets_box for one segment against many boxes: what depends on the segment alone
// is computed once, and each box is decided without branches by the bounding boxes and
// the same orientation filter as orientation() above (both corners' determinants against
// Shewchuk's bound). Only a box whose boxes overlap and where the filter cannot certify
// a corner's side goes to segment_meets_box, so every answer is the exact one.
class SegmentBoxTest {
 public:
  explicit SegmentBoxTest(const Segment& s)
      : segment_(s),
        extent_(bounding_box(s)),
        dx_(s.target.x - s.source.x),
        dy_(s.target.y - s.source.y),
        same_signs_((s.target.x >= s.source.x) == (s.target.y >= s.source.y)) {}

  bool operator()(const Box& b) const {
    const bool overlap = (extent_.min.x <= b.max.x) & (b.min.x <= extent_.max.x) & (extent_.min.y <= b.max.y) &
                         (b.min.y <= extent_.max.y);
    if (!overlap) return false;
    // The corners extreme along the segment's normal, as segment_meets_box picks them.
    const double a_y = same_signs_ ? b.max.y : b.min.y;
    const double b_y = same_signs_ ? b.min.y : b.max.y;
    const Side a = side_of(b.min.x, a_y);
    const Side c = side_of(b.max.x, b_y);
    const bool certain = (a.left | a.right) & (c.left | c.right);
    if (overlap & !certain) [[unlikely]] {
      return segment_meets_box(segment_, b);
    }
    return overlap & (a.left != c.left);
  }

 private:
  struct Side {
    bool left, right;  // certified strictly left or right of the segment's line; neither if unsure
  };
  Side side_of(double x, double y) const {
    const double left = dx_ * (y - segment_.source.y);
    const double right = dy_ * (x - segment_.source.x);
    const double determinant = left - right;
    const double magnitude = std::abs(left) + std::abs(right);
    constexpr double unit_roundoff = 0x1p-53;
    constexpr double error_factor = (3 + 16 * unit_roundoff) * unit_roundoff;
    const double error_bound = error_factor * magnitude;
    const bool representable = magnitude >= 0x1p-900;
    const bool left_side = representable & (determinant > error_bound);
    const bool right_side = representable & (-determinant > error_bound);
    return {left_side, right_side};
  }

  Segment segment_;
  Box extent_;
  double dx_, dy_;
  bool same_signs_;
};

}  // namespace replan::geometry::exact
