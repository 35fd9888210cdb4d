// What the robot can tell of the moving obstacles' motion: their footprints as it senses
// them each tick (the known checker's moving set), velocities by finite differences of two
// consecutive sightings, and speeds as the longest of those displacements (the thesis's
// obstacles keep their speed and only turn, section 4.1.1). The true motion is never read.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "geometry/collision/moving_obstacle_set.h"
#include "geometry/exact/primitives.h"

namespace replan::planners {

struct SensedObstacle {
  geometry::ObstacleId id = 0;
  geometry::Box box;           // as the known checker holds it: inflated by the robot's half-size
  geometry::Point per_tick{};  // estimated displacement over one tick
  // The longest displacement over one tick sensed so far; none until seen moving.
  std::optional<double> speed_per_tick;
};

class ObstacleMotionEstimate {
 public:
  // Takes the sightings at simulated time `now`. The tick is the shortest interval between
  // two sightings (every tick in work mode; a planner that overran a tick sees fewer), and
  // a displacement over several ticks is spread evenly over them. An obstacle seen for the
  // first time is taken as standing still.
  void observe(const geometry::MovingObstacleSet& sensed, double now);
  const std::vector<SensedObstacle>& obstacles() const { return obstacles_; }

 private:
  std::vector<SensedObstacle> obstacles_;
  std::map<geometry::ObstacleId, geometry::Box> previous_;
  std::map<geometry::ObstacleId, double> speeds_;
  double previous_time_ = 0;
  double tick_ = 0;  // 0 until two sightings
};

}  // namespace replan::planners
