// The rounded constructions of geometry/exact: where a segment leaves a box, and the
// distance between two points, on hand-worked cases.
#include "geometry/exact/segment_box.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace replan::geometry;

TEST_CASE("exit_parameter: where a segment leaves a box", "[segment-box]") {
  const Box box{{-1, -1}, {5, 1}};
  // From the centre line, right: x = 5 at a half of 0 -> 10.
  CHECK(exit_parameter(Segment{{0, 0}, {10, 0}}, box) == 0.5);
  // Left: x = -1 at a tenth of 0 -> -10.
  CHECK(exit_parameter(Segment{{0, 0}, {-10, 0}}, box) == 0.1);
  // Through the box from outside: it leaves at x = 5, three quarters of -7 -> 9.
  CHECK(exit_parameter(Segment{{-7, 0}, {9, 0}}, box) == 0.75);
  // Diagonally: y = 1 at a quarter, before x = 5 at five eighths.
  CHECK(exit_parameter(Segment{{0, 0}, {8, 4}}, box) == 0.25);
  // Ending inside: it never leaves, t = 1.
  CHECK(exit_parameter(Segment{{0, 0}, {2, 0.5}}, box) == 1);
  // Leaving at its source on the boundary: 0, never negative.
  CHECK(exit_parameter(Segment{{5, 0}, {6, 0}}, box) == 0);
  CHECK(exit_parameter(Segment{{6, 0}, {7, 0}}, box) == 0);
  // A point inside stays: 1.
  CHECK(exit_parameter(Segment{{1, 0}, {1, 0}}, box) == 1);
}

TEST_CASE("distance between two points", "[segment-box]") {
  CHECK(distance(Point{0, 0}, Point{3, 4}) == 5);
  CHECK(distance(Point{1, 1}, Point{1, 1}) == 0);
  CHECK(distance(Point{-2, 7}, Point{10, 2}) == 13);  // 12, 5, 13
  // No overflow where the squares would: 3e300, 4e300 -> 5e300 within an ulp.
  const double far = distance(Point{0, 0}, Point{3e300, 4e300});
  CHECK(std::isfinite(far));
  CHECK(far == Approx(5e300).epsilon(1e-15));
  // The same double either way round.
  const Point a{0.1, 0.7};
  const Point b{-3.3, 1e-3};
  CHECK(distance(a, b) == distance(b, a));
}
