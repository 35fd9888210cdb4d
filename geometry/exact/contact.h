// Where a motion first meets an obstacle.
#pragma once

#include <limits>
#include <optional>

#include "geometry/exact/primitives.h"

namespace replan::geometry {

// The id given to the map's boundary when a motion leaves the map.
inline constexpr ObstacleId map_boundary_id = std::numeric_limits<ObstacleId>::max();

struct Contact {
  ObstacleId obstacle = 0;  // which obstacle is met first (certified to be met)
  double parameter = 0;     // where along the segment, in [0, 1] (rounded construction)
  Point point;              // the segment's point at that parameter (rounded construction)
};

// Far above the rounding error of entry parameters in [0, 1]: a contact whose rounded
// parameter is more than this beyond another's cannot truly come first.
inline constexpr double entry_order_tolerance = 1e-9;

// Keeps in `first` whichever contact comes first along the segment, ties to the lesser
// id, so the answer does not depend on the order obstacles are visited in.
inline void keep_first(std::optional<Contact>& first, const Contact& candidate) {
  if (!first || candidate.parameter < first->parameter ||
      (candidate.parameter == first->parameter && candidate.obstacle < first->obstacle)) {
    first = candidate;
  }
}

}  // namespace replan::geometry
