#include "experiments/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "experiments/sim/true_world_setup.h"
#include "geometry/exact/swept_contact.h"

namespace replan::experiments {
namespace {

double distance_to_box(geometry::Point p, const geometry::Box& box) {
  const double dx = std::max({box.min.x - p.x, 0.0, p.x - box.max.x});
  const double dy = std::max({box.min.y - p.y, 0.0, p.y - box.max.y});
  return std::hypot(dx, dy);
}

// Between two axis-aligned boxes: the gaps along each axis, combined.
double distance_between(const geometry::Box& a, const geometry::Box& b) {
  const double dx = std::max({b.min.x - a.max.x, 0.0, a.min.x - b.max.x});
  const double dy = std::max({b.min.y - a.max.y, 0.0, a.min.y - b.max.y});
  return std::hypot(dx, dy);
}

geometry::Box square_around(geometry::Point centre, double half_size) {
  return {{centre.x - half_size, centre.y - half_size}, {centre.x + half_size, centre.y + half_size}};
}

}  // namespace

World::World(const Scenario& scenario, geometry::Map map, std::vector<Square> moving_starts, Random random)
    : map_(std::move(map)),
      robot_half_size_(map_.robot_half_size),
      sensor_range_(scenario.sensor_range),
      true_static_(load_collision_checker(map_, map_.robot_half_size, geometry::HiddenObstacles::included)),
      known_(load_collision_checker(map_, map_.robot_half_size, geometry::HiddenObstacles::excluded)),
      motion_(map_, std::move(moving_starts), min_moving_speed(scenario), max_moving_speed(scenario),
              scenario.moving.mean_run_seconds, std::move(random)),
      moving_half_size_(scenario.moving.half_size),
      tick_seconds_(scenario.tick_seconds),
      robot_(*map_.start),
      revealed_(map_.obstacles.size(), false),
      min_clearance_(std::numeric_limits<double>::infinity()) {
  for (const geometry::Obstacle& obstacle : map_.obstacles) {
    if (obstacle.kind == geometry::ObstacleKind::hidden) still_hidden_.push_back(obstacle.id);
  }
  for (std::size_t i = 0; i < motion_.size(); ++i) known_.set_moving(moving_id(i), motion_.footprint(i));
  sense();
  min_clearance_ = clearance();
}

geometry::ObstacleId World::moving_id(std::size_t index) const {
  return static_cast<geometry::ObstacleId>(map_.obstacles.size() + index);
}

void World::advance(const RobotMotion& robot_motion) {
  // Every obstacle is listed once, from where the planner last saw it to where it is now.
  const bool moves_unseen = !changes_.moved.empty();
  std::vector<geometry::Box> moving_before(motion_.size());
  for (std::size_t i = 0; i < motion_.size(); ++i) moving_before[i] = motion_.footprint(i);
  motion_.advance(tick_seconds_);
  record_contacts(robot_motion, moving_before);
  for (std::size_t i = 0; i < motion_.size(); ++i) {
    const geometry::Box after = motion_.footprint(i);
    known_.set_moving(moving_id(i), after);
    if (moves_unseen) {
      changes_.moved[i].after = after;
    } else {
      changes_.moved.push_back({moving_id(i), moving_before[i], after});
    }
  }
  robot_ = robot_motion.end();
  ++ticks_;
  sense();
  min_clearance_ = std::min(min_clearance_, clearance());
}

void World::record_contacts(const RobotMotion& robot_motion, const std::vector<geometry::Box>& moving_before) {
  // The earliest contact of the tick with each obstacle; pieces come in time order.
  std::map<geometry::ObstacleId, ContactEvent> earliest;
  const auto touch = [&](geometry::ObstacleId id, const RobotMotion::Piece& piece, double piece_parameter) {
    if (earliest.count(id)) return;
    const geometry::Segment& step = piece.motion;
    const geometry::Point at{step.source.x + piece_parameter * (step.target.x - step.source.x),
                             step.source.y + piece_parameter * (step.target.y - step.source.y)};
    const double fraction = piece.start_time + piece_parameter * (piece.end_time - piece.start_time);
    earliest[id] = {now() + fraction * tick_seconds_, id, at};
  };
  for (const RobotMotion::Piece& piece : robot_motion.pieces()) {
    // Planners never see hidden obstacles closer than the sensor range, far more than a
    // step, so a static contact means a planner drove into a known obstacle: the first
    // along the piece is reason enough to count it.
    if (const auto hit = true_static_.first_contact(piece.motion, geometry::ObstacleScope::static_only)) {
      touch(hit->obstacle, piece, hit->parameter);
    }
    for (std::size_t i = 0; i < motion_.size(); ++i) {
      const geometry::MovingBox obstacle{moving_before[i], motion_.displacement_last_tick(i)};
      if (const auto hit =
              geometry::swept_contact(piece.motion, robot_half_size_, obstacle, {piece.start_time, piece.end_time})) {
        touch(moving_id(i), piece, hit->parameter);
      }
    }
  }
  std::set<geometry::ObstacleId> touching;
  std::vector<ContactEvent> events;
  for (const auto& [id, event] : earliest) {
    touching.insert(id);
    if (!touching_.count(id)) events.push_back(event);  // else the same contact, going on
  }
  std::sort(events.begin(), events.end(), [](const ContactEvent& a, const ContactEvent& b) {
    return a.time < b.time || (a.time == b.time && a.obstacle < b.obstacle);
  });
  contacts_.insert(contacts_.end(), events.begin(), events.end());
  touching_ = std::move(touching);
}

void World::sense() {
  std::vector<geometry::ObstacleId> unseen;
  for (const geometry::ObstacleId id : still_hidden_) {
    const geometry::Obstacle& obstacle = map_.obstacles[id];
    if (distance_to_box(robot_, obstacle.box) <= sensor_range_) {
      revealed_[id] = true;
      known_.add_static(obstacle);
      changes_.appeared.push_back(obstacle);
    } else {
      unseen.push_back(id);
    }
  }
  still_hidden_ = std::move(unseen);
}

double World::clearance() const {
  const geometry::Box robot = square_around(robot_, robot_half_size_);
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < motion_.size(); ++i)
    least = std::min(least, distance_between(robot, motion_.footprint(i)));
  return least_static_distance(robot, least);
}

// A box whose distance from `robot`, as computed, is at most d meets the robot grown by
// reach_beyond(d), far past d for the rounding of the distance and of the growing; so once
// the cells read cover the robot grown so for the least distance found, no obstacle filed
// elsewhere comes nearer. Growing until that holds reads a few cells on a dense map; where
// the reach would span the map, reading every obstacle costs no more.
double World::least_static_distance(const geometry::Box& robot, double least) const {
  const double scale =
      std::max({std::abs(robot.min.x), std::abs(robot.min.y), std::abs(robot.max.x), std::abs(robot.max.y)});
  const auto reach_beyond = [scale](double distance) { return distance + (distance + scale) * 0x1p-20; };
  const geometry::StaticObstacleIndex& index = true_static_.static_obstacles();
  const double map_span = std::max(map_.bounds.width(), map_.bounds.height());
  for (double reach = std::min(reach_beyond(least), index.cell_size()); reach < map_span;) {
    index.visit_overlapping(geometry::inflate(robot, reach), [&](const geometry::IndexedBox& candidate) {
      least = std::min(least, distance_between(robot, map_.obstacles[candidate.id].box));
    });
    if (reach_beyond(least) <= reach) return least;
    reach = std::isfinite(least) ? reach_beyond(least) : 4 * reach;
  }
  for (const geometry::Obstacle& obstacle : map_.obstacles)
    least = std::min(least, distance_between(robot, obstacle.box));
  return least;
}

}  // namespace replan::experiments
