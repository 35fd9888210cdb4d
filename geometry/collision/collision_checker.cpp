#include "geometry/collision/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/exact/segment_box.h"

namespace replan::geometry {

double CollisionChecker::default_cell_size(const Box& map_bounds) {
  constexpr double cells_along_longer_side = 50;
  const double longer_side = std::max(map_bounds.width(), map_bounds.height());
  return longer_side > 0 && std::isfinite(longer_side) ? longer_side / cells_along_longer_side : 1.0;
}

CollisionChecker::CollisionChecker(const Box& map_bounds, double robot_half_size)
    : CollisionChecker(map_bounds, robot_half_size, default_cell_size(map_bounds)) {}

CollisionChecker::CollisionChecker(const Box& map_bounds, double robot_half_size, double cell_size)
    : map_bounds_(map_bounds),
      robot_half_size_(robot_half_size),
      free_bounds_(deflate(map_bounds, robot_half_size)),
      static_index_(map_bounds, cell_size),
      moving_(map_bounds, cell_size) {
  if (!(robot_half_size >= 0) || !std::isfinite(robot_half_size)) {
    throw std::invalid_argument("CollisionChecker: the robot half-size must be finite and non-negative");
  }
}

void CollisionChecker::add_static(const Obstacle& obstacle) {
  static_index_.insert(obstacle.id, inflate(obstacle.box, robot_half_size_));
}

void CollisionChecker::set_moving(ObstacleId id, const Box& footprint) {
  moving_.set(id, inflate(footprint, robot_half_size_));
}

void CollisionChecker::remove_moving(ObstacleId id) { moving_.erase(id); }

bool CollisionChecker::is_inside_free_bounds(Point p) const {
  return free_bounds_.min.x < p.x && p.x < free_bounds_.max.x && free_bounds_.min.y < p.y && p.y < free_bounds_.max.y;
}

bool CollisionChecker::is_free(Point p, ObstacleScope scope) const {
  ++collision_checks_;
  return is_inside_free_bounds(p) && static_index_.is_free(p, work_) &&
         (scope == ObstacleScope::static_only || moving_.is_free(p, work_));
}

bool CollisionChecker::is_free(const Segment& s, ObstacleScope scope) const {
  ++collision_checks_;
  // The free bounds are convex, so both ends inside means the whole segment is.
  return is_inside_free_bounds(s.source) && is_inside_free_bounds(s.target) && static_index_.is_free(s, work_) &&
         (scope == ObstacleScope::static_only || moving_.is_free(s, work_));
}

std::optional<Contact> CollisionChecker::first_contact(const Segment& s, ObstacleScope scope) const {
  ++collision_checks_;
  std::optional<Contact> first = static_index_.first_contact(s, work_);
  if (scope == ObstacleScope::static_and_moving) {
    if (const auto moving = moving_.first_contact(s, work_)) keep_first(first, *moving);
  }
  if (!is_inside_free_bounds(s.source) || !is_inside_free_bounds(s.target)) {
    const double t = is_inside_free_bounds(s.source) ? exit_parameter(s, free_bounds_) : 0.0;
    keep_first(first, {map_boundary_id, t, point_at(s, t)});
  }
  return first;
}

}  // namespace replan::geometry
