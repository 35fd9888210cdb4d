// The true world of one run: the map with every obstacle, the moving obstacles' motion,
// the sensor, and what the robot knows. Planners see only known(); the robot's motion is
// checked against the true world.
//
// A tick is simultaneous: over [t, t + dt] the robot drives its step (straight pieces,
// turning at waypoints) while every moving obstacle drives its own straight step, and
// their contact is decided piece by piece by the exact swept test (over a piece their
// relative motion is linear). Sensing happens at the end of the tick.
#pragma once

#include <optional>
#include <set>
#include <vector>

#include "experiments/scenario/scenario.h"
#include "experiments/sim/moving_obstacle_motion.h"
#include "experiments/sim/robot_motion.h"
#include "experiments/sim/square.h"
#include "geometry/base/random.h"
#include "geometry/collision/collision_checker.h"
#include "geometry/maps/map.h"
#include "planners/core/world_changes.h"

namespace replan::experiments {

struct ContactEvent {
  double time = 0;  // simulated seconds at which the robot first touched the obstacle
  geometry::ObstacleId obstacle = 0;
  geometry::Point robot;  // the robot's centre then (rounded)
};

class World {
 public:
  // `map` is the true map (for the unknown environment with every static obstacle
  // already marked hidden); `moving_starts` the moving obstacles' initial squares.
  World(const Scenario& scenario, geometry::Map map, std::vector<Square> moving_starts, Random random);

  const geometry::Map& map() const { return map_; }
  const geometry::CollisionChecker& known() const { return known_; }
  // What became known or moved since the planner last saw the changes (the initial sensing
  // before the first call). They pile up over ticks the planner skips, as when an overrun
  // stalls it in wall-clock mode, so a repair planner never misses an obstacle.
  const planners::WorldChanges& changes() const { return changes_; }
  void forget_changes() { changes_ = {}; }
  geometry::Point robot() const { return robot_; }
  // Simulated seconds: ticks times the tick length, never a running sum that drifts.
  double now() const { return static_cast<double>(ticks_) * tick_seconds_; }

  // One tick: the robot drives `robot_motion` while the obstacles move.
  void advance(const RobotMotion& robot_motion);
  std::uint64_t ticks() const { return ticks_; }

  const std::vector<ContactEvent>& contacts() const { return contacts_; }
  // Over the ends of all ticks so far: the least Euclidean distance between the robot's
  // square and any obstacle of the true world (0 when touching).
  double min_clearance() const { return min_clearance_; }
  const std::vector<bool>& revealed() const { return revealed_; }
  std::size_t moving_count() const { return motion_.size(); }
  geometry::Point moving_centre(std::size_t index) const { return motion_.centre(index); }
  // The obstacle's square now and how it moved in the last tick (straight, at one speed).
  geometry::Box moving_footprint(std::size_t index) const { return motion_.footprint(index); }
  geometry::Point moving_displacement_last_tick(std::size_t index) const {
    return motion_.displacement_last_tick(index);
  }
  double moving_half_size() const { return moving_half_size_; }
  // Ids of moving obstacles follow the map's obstacles.
  geometry::ObstacleId moving_id(std::size_t index) const;

 private:
  void sense();
  void record_contacts(const RobotMotion& robot_motion, const std::vector<geometry::Box>& moving_before);
  double clearance() const;
  // The least of `least` and the distances from `robot` to the map's obstacles.
  double least_static_distance(const geometry::Box& robot, double least) const;

  geometry::Map map_;
  double robot_half_size_;
  double sensor_range_;
  geometry::CollisionChecker true_static_;
  geometry::CollisionChecker known_;
  MovingObstacleMotion motion_;
  double moving_half_size_;
  double tick_seconds_;
  geometry::Point robot_;
  std::uint64_t ticks_ = 0;
  std::vector<bool> revealed_;  // by obstacle id
  std::vector<geometry::ObstacleId> still_hidden_;
  planners::WorldChanges changes_;
  std::set<geometry::ObstacleId> touching_;  // obstacles in contact during the last tick
  std::vector<ContactEvent> contacts_;
  double min_clearance_;
};

}  // namespace replan::experiments
