// An independent exact oracle for collision questions, in GMP rationals. It shares no
// code with geometry/: it clips the segment's parameter interval against each slab
// (Liang-Barsky in exact arithmetic) where the production code uses separating axes and
// orientation predicates, and it inflates boxes exactly where production rounds outward.
#pragma once

#include <gmpxx.h>

#include <optional>
#include <vector>

#include "geometry/maps/map.h"

namespace replan::testing {

struct ExactBox {
  mpq_class min_x, min_y, max_x, max_y;
  geometry::ObstacleId id = 0;
};

ExactBox exact_inflate(const geometry::Box& box, double half_size, geometry::ObstacleId id = 0);

// The least t in [0, 1] with source + t (target - source) in the closed box, if any.
std::optional<mpq_class> exact_entry(const geometry::Segment& segment, const ExactBox& box);

struct ExactContact {
  geometry::ObstacleId obstacle;
  mpq_class parameter;
};

// A world of closed boxes inside the open free bounds (the map shrunk by the half-size).
class ExactWorld {
 public:
  ExactWorld(const geometry::Map& map, bool include_hidden);
  bool is_free(const geometry::Segment& segment) const;
  // The first obstacle met, least entry parameter, ties to the least id; not the boundary.
  std::optional<ExactContact> first_obstacle(const geometry::Segment& segment) const;
  bool is_inside_free_bounds(geometry::Point p) const;
  const std::vector<ExactBox>& boxes() const { return boxes_; }

 private:
  // Exact double comparisons against each box's rounded-outward hull keep the oracle fast
  // without deciding anything: only boxes whose hull meets the segment's hull are tested.
  std::vector<geometry::Box> hulls_;
  std::vector<ExactBox> boxes_;
  ExactBox free_bounds_;
};

}  // namespace replan::testing
