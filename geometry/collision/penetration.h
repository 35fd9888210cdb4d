// How deep a motion goes into the obstacles it meets, decided and measured exactly, for
// re-checking paths from any source (`replan verify`).
//
// The penetration depth of a segment into a closed box B (an obstacle inflated by the
// robot's half-size, in exact arithmetic) is the largest distance from a point of the
// segment inside B to B's boundary:
//
//   depth = max over t in [0, 1] of  min(x(t) - xmin, xmax - x(t), y(t) - ymin, ymax - y(t)).
//
// It is >= 0 exactly when the segment meets B (0 when it only touches B's boundary, which
// the closed-set contract counts as a collision). For the map's boundary it is the
// largest distance the segment goes outside the open box the robot's centre may occupy
// (0 when it touches that box's edge). Both are computed exactly in rationals (the
// minimum of four linear functions is concave, so its maximum is at an end of the
// segment or where two of them cross) and reported as a double within one unit in the last
// place of the exact value.
#pragma once

#include <memory>
#include <vector>

#include "geometry/exact/primitives.h"
#include "geometry/maps/map.h"

namespace replan::geometry {

struct Penetration {
  ObstacleId obstacle = 0;  // map_boundary_id (contact.h) for the map's boundary
  double depth = 0;         // the exact depth, within one ulp
};

class PenetrationChecker {
 public:
  // Every obstacle of the map, hidden ones included: the true world.
  explicit PenetrationChecker(const Map& map);
  ~PenetrationChecker();
  PenetrationChecker(const PenetrationChecker&) = delete;
  PenetrationChecker& operator=(const PenetrationChecker&) = delete;

  // What the segment meets, each with its depth: obstacles by increasing id, then the
  // boundary. Empty when the motion is free.
  std::vector<Penetration> penetrations(const Segment& segment) const;

 private:
  struct ExactBoxes;
  std::vector<Box> hulls_;  // each inflated obstacle rounded outward: a filter that decides nothing
  std::unique_ptr<ExactBoxes> exact_;
};

}  // namespace replan::geometry
