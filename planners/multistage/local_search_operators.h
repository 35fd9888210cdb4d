// The informed local search of the thesis's multi-stage planner (Barriga 2009, §3.2,
// algorithms 3.5 arc and 3.6 mut): two random changes near a colliding segment of a path,
// each kept only when the segments it creates are collision free. They work on plain
// waypoint lists, so any planner that holds paths (EP/N's individuals, say) can use them.
//
// Offsets are drawn uniformly from [-vicinity, vicinity), the thesis's
// random(-vicinity, vicinity), with Random's own conversions. The new segments are
// checked in path order, stopping at the first blocked one.
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/base/random.h"
#include "geometry/collision/collision_checker.h"

namespace replan::planners {

// Algorithm 3.5, after Alfaro & Riff 2005: a square arc beside the segment from
// waypoints[segment] to waypoints[segment + 1]. Both ends are shifted by one offset along
// one axis (x or y, equally likely), and the two shifted points are inserted between them
// if point1-new1-new2-point2 is free. Returns whether they were inserted. Up to three
// counted checks; throws std::invalid_argument unless segment + 1 < waypoints.size().
bool try_arc(std::vector<geometry::Point>& waypoints, std::size_t segment, double vicinity,
             const geometry::CollisionChecker& known, Random& random,
             geometry::ObstacleScope scope = geometry::ObstacleScope::static_and_moving);

// Algorithm 3.6, after Xiao et al. 1997: moves waypoints[point] by independent offsets in
// x and y, kept if the segments before and after it are free. Returns whether it moved.
// Up to two counted checks; the ends of a path (the robot, the goal) never move, so it
// throws std::invalid_argument unless 0 < point < waypoints.size() - 1.
bool try_mutation(std::vector<geometry::Point>& waypoints, std::size_t point, double vicinity,
                  const geometry::CollisionChecker& known, Random& random,
                  geometry::ObstacleScope scope = geometry::ObstacleScope::static_and_moving);

}  // namespace replan::planners
