// Plain value types every layer of replan uses. They hold doubles only; CGAL stays
// behind geometry/kernel.h so headers outside geometry/ need none of its templates.
//
// Coordinates follow the thesis's figures: x to the right, y down, origin at the
// top-left corner of the map, in map units.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace replan::geometry {

struct Point {
  double x = 0;
  double y = 0;
  friend bool operator==(const Point&, const Point&) = default;
};

struct Segment {
  Point source;
  Point target;
  friend bool operator==(const Segment&, const Segment&) = default;
};

// Closed axis-aligned box [min.x, max.x] x [min.y, max.y]; min <= max in both axes.
struct Box {
  Point min;
  Point max;
  double width() const { return max.x - min.x; }
  double height() const { return max.y - min.y; }
  friend bool operator==(const Box&, const Box&) = default;
};

using ObstacleId = std::uint32_t;

// Euclidean, as hypot computes it: no overflow or underflow in the squares, and the same
// double either way round (b - a is exactly -(a - b)).
inline double distance(Point a, Point b) { return std::hypot(b.x - a.x, b.y - a.y); }

}  // namespace replan::geometry
