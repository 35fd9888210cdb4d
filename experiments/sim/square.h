// A moving obstacle's shape and place: an axis-aligned square given by its centre and
// half-size, as the scenario files write them (`x y half_size`).
#pragma once

#include "geometry/exact/box_ops.h"
#include "geometry/exact/primitives.h"

namespace replan::experiments {

struct Square {
  geometry::Point centre;
  double half_size = 0;
};

// The square as a box, rounded outward so that it contains the true square: checks
// against it never miss a collision.
inline geometry::Box footprint(const Square& square) {
  return geometry::inflate({square.centre, square.centre}, square.half_size);
}

}  // namespace replan::experiments
