// The one door through which planners ask whether the robot may be somewhere or move
// somewhere. It holds what the robot knows (static obstacles in a grid index, moving
// obstacles in a grid of their own), answers in configuration space (obstacles inflated by the
// robot's half-size, so the robot is a point), and counts every question: the thesis's
// collision checks (C.C.).
//
// Semantics: closed sets. A robot touching an obstacle's boundary or corner, or the map's
// boundary, is in collision. Every "free" is certified by exact predicates.
#pragma once

#include <cstdint>
#include <optional>

#include "geometry/collision/collision_work.h"
#include "geometry/collision/moving_obstacle_set.h"
#include "geometry/collision/static_obstacle_index.h"
#include "geometry/exact/contact.h"
#include "geometry/maps/obstacle.h"

namespace replan::geometry {

enum class ObstacleScope {
  static_only,  // the thesis's first stages plan around static obstacles only
  static_and_moving,
};

class CollisionChecker {
 public:
  // About 50 grid cells along the map's longer side: 16 units, a robot's size, on the
  // thesis's maps, and under two cells of a 64 x 64 MovingAI grid, where a box is a
  // cell or a few (see the index benchmark and `replan bench`).
  static double default_cell_size(const Box& map_bounds);

  CollisionChecker(const Box& map_bounds, double robot_half_size);
  CollisionChecker(const Box& map_bounds, double robot_half_size, double cell_size);

  // Obstacles are given by their own footprint; the checker inflates them.
  void add_static(const Obstacle& obstacle);
  void set_moving(ObstacleId id, const Box& footprint);
  void remove_moving(ObstacleId id);

  bool is_free(Point p, ObstacleScope scope = ObstacleScope::static_and_moving) const;
  bool is_free(const Segment& s, ObstacleScope scope = ObstacleScope::static_and_moving) const;
  // What the segment meets first, the map's boundary included (as map_boundary_id).
  std::optional<Contact> first_contact(const Segment& s, ObstacleScope scope = ObstacleScope::static_and_moving) const;

  std::uint64_t collision_checks() const { return collision_checks_; }
  void reset_collision_checks() {
    collision_checks_ = 0;
    work_ = {};
  }
  // What the queries counted by collision_checks() did (collision_work.h).
  const CollisionWork& collision_work() const { return work_; }

  double robot_half_size() const { return robot_half_size_; }
  const Box& map_bounds() const { return map_bounds_; }
  // Where the robot's centre may be: the map's bounds shrunk by the half-size, open.
  const Box& free_bounds() const { return free_bounds_; }
  const StaticObstacleIndex& static_obstacles() const { return static_index_; }
  const MovingObstacleSet& moving_obstacles() const { return moving_; }

 private:
  bool is_inside_free_bounds(Point p) const;

  Box map_bounds_;
  double robot_half_size_;
  Box free_bounds_;
  StaticObstacleIndex static_index_;
  MovingObstacleSet moving_;
  mutable std::uint64_t collision_checks_ = 0;
  mutable CollisionWork work_;
};

}  // namespace replan::geometry
