// The benchmarks' query load: RRT-sized motions, 5 to 100 units, from uniform points.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "geometry/exact/primitives.h"

namespace replan::benchmarks {

inline std::vector<geometry::Segment> rrt_segments(const geometry::Box& bounds) {
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> x(bounds.min.x, bounds.max.x), y(bounds.min.y, bounds.max.y), length(5, 100),
      angle(0, 6.283185307179586);
  std::vector<geometry::Segment> segments;
  for (int i = 0; i < 4096; ++i) {
    const geometry::Point p{x(random), y(random)};
    const double l = length(random), a = angle(random);
    segments.push_back({p, {p.x + l * std::cos(a), p.y + l * std::sin(a)}});
  }
  return segments;
}

}  // namespace replan::benchmarks
