// The textbook slab test in doubles, as many planners write it: what the exact test is
// measured against, for its errors (the tests) and its speed (the benchmarks).
#pragma once

#include <algorithm>
#include <utility>

#include "geometry/exact/primitives.h"

namespace replan::testing {

inline bool floating_slab_test(const geometry::Segment& s, const geometry::Box& b) {
  double low = 0, high = 1;
  const double d[2] = {s.target.x - s.source.x, s.target.y - s.source.y};
  const double o[2] = {s.source.x, s.source.y};
  const double lo[2] = {b.min.x, b.min.y}, hi[2] = {b.max.x, b.max.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (o[axis] < lo[axis] || o[axis] > hi[axis]) return false;
      continue;
    }
    double t0 = (lo[axis] - o[axis]) / d[axis], t1 = (hi[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    low = std::max(low, t0);
    high = std::min(high, t1);
  }
  return low <= high;
}

}  // namespace replan::testing
