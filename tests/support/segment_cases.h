// Random query segments for oracle comparisons, biased towards the degenerate ones that
// break floating-point tests: through corners, along edges, ending on edges, zero length.
#pragma once

#include <random>
#include <vector>

#include "geometry/exact/primitives.h"

namespace replan::testing {

class SegmentCases {
 public:
  // `boxes` are the configuration-space boxes whose corners and edges the cases aim at.
  SegmentCases(geometry::Box region, std::vector<geometry::Box> boxes, std::uint64_t seed);
  geometry::Segment next();

 private:
  geometry::Point uniform_point();
  geometry::Point near(geometry::Point p, double radius);
  geometry::Point corner_of_random_box();
  geometry::Point on_edge_of_random_box();

  geometry::Box region_;
  std::vector<geometry::Box> boxes_;
  std::mt19937_64 random_;
};

}  // namespace replan::testing
