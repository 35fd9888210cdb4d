// The motion of the dynamic environment's moving obstacles (thesis §4.1.1: squares with a
// random speed between 10 % and 55 % of the robot's). Each runs straight and turns to a
// uniformly random heading at exponentially distributed times, so the robot cannot
// predict it; it reflects off walls and the map's borders and never touches a static
// obstacle, hidden ones included. Obstacles ignore each other and the robot.
#pragma once

#include <cstddef>
#include <vector>

#include "experiments/sim/square.h"
#include "experiments/sim/true_world_checkers.h"
#include "geometry/base/random.h"
#include "geometry/maps/map.h"

namespace replan::experiments {

class MovingObstacleMotion {
 public:
  // `world` is the true map; `starts` must not touch its obstacles or bounds. Speeds (map
  // units per second) are drawn uniformly in [min_speed, max_speed], headings uniformly,
  // all from `random`. Throws std::invalid_argument on a bad start or parameter.
  MovingObstacleMotion(const geometry::Map& world, std::vector<Square> starts, double min_speed, double max_speed,
                       double mean_run_seconds, Random random);

  // One tick. Heading changes fall due in continuous time; each takes effect at the first
  // tick that starts at or after it.
  void advance(double seconds);

  std::size_t size() const { return movers_.size(); }
  geometry::Point centre(std::size_t i) const { return movers_[i].square.centre; }
  double half_size(std::size_t i) const { return movers_[i].square.half_size; }
  geometry::Box footprint(std::size_t i) const { return experiments::footprint(movers_[i].square); }
  geometry::Point displacement_last_tick(std::size_t i) const { return movers_[i].displacement_last_tick; }
  double speed(std::size_t i) const { return movers_[i].speed; }

 private:
  struct Mover {
    Square square;
    double speed = 0;
    geometry::Point velocity;
    double seconds_to_turn = 0;
    geometry::Point displacement_last_tick;
  };

  geometry::Point random_velocity(double speed);
  void step(Mover& mover, double seconds);

  TrueWorldCheckers checkers_;
  std::vector<Mover> movers_;
  double mean_run_seconds_;
  Random random_;
};

}  // namespace replan::experiments
