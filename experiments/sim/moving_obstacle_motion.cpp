#include "experiments/sim/moving_obstacle_motion.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace replan::experiments {

using geometry::ObstacleScope;
using geometry::Point;
using geometry::Segment;

MovingObstacleMotion::MovingObstacleMotion(const geometry::Map& world, std::vector<Square> starts, double min_speed,
                                           double max_speed, double mean_run_seconds, Random random)
    : checkers_(world), mean_run_seconds_(mean_run_seconds), random_(random) {
  if (!(0 <= min_speed && min_speed <= max_speed && std::isfinite(max_speed))) {
    throw std::invalid_argument("moving obstacles: speeds need 0 <= min_speed <= max_speed, finite");
  }
  // An infinite mean would make the exponential draw NaN when the uniform one is 0.
  if (!(mean_run_seconds > 0 && std::isfinite(mean_run_seconds))) {
    throw std::invalid_argument("moving obstacles: the mean run time must be positive and finite");
  }
  movers_.reserve(starts.size());
  for (const Square& start : starts) {
    if (!checkers_.for_half_size(start.half_size).is_free(start.centre, ObstacleScope::static_only)) {
      throw std::invalid_argument("moving obstacle " + std::to_string(movers_.size()) + " at (" +
                                  std::to_string(start.centre.x) + ", " + std::to_string(start.centre.y) +
                                  ") touches an obstacle or the map's boundary");
    }
    Mover mover{start, random_.uniform(min_speed, max_speed), {}, 0, {}};
    mover.velocity = random_velocity(mover.speed);
    mover.seconds_to_turn = random_.exponential(mean_run_seconds_);
    movers_.push_back(mover);
  }
}

// A uniform direction without trigonometry, whose results vary between math libraries:
// a uniform point of the unit disc, normalised (sqrt is correctly rounded everywhere).
Point MovingObstacleMotion::random_velocity(double speed) {
  for (;;) {
    const double x = random_.uniform(-1, 1);
    const double y = random_.uniform(-1, 1);
    const double squared_norm = x * x + y * y;
    if (squared_norm > 0 && squared_norm <= 1) {
      const double scale = speed / std::sqrt(squared_norm);
      return {x * scale, y * scale};
    }
  }
}

void MovingObstacleMotion::advance(double seconds) {
  for (Mover& mover : movers_) {
    if (mover.seconds_to_turn <= 0) {
      mover.velocity = random_velocity(mover.speed);
      // Several changes due within one tick merge into one; the process keeps its times.
      while (mover.seconds_to_turn <= 0) mover.seconds_to_turn += random_.exponential(mean_run_seconds_);
    }
    step(mover, seconds);
    mover.seconds_to_turn -= seconds;
  }
}

// Walls are axis-aligned, so a blocked step reflects by flipping one velocity component,
// or both at a corner. The step is checked whole from where the obstacle is, which
// certifies the swept square; a reflected step starts afresh there rather than at the
// wall, an error under a tick's travel (4.1 units at the default scenario's top speed).
void MovingObstacleMotion::step(Mover& mover, double seconds) {
  const geometry::CollisionChecker& checker = checkers_.for_half_size(mover.square.half_size);
  const Point from = mover.square.centre;
  const Point v = mover.velocity;
  for (const Point velocity : {v, Point{-v.x, v.y}, Point{v.x, -v.y}, Point{-v.x, -v.y}}) {
    const Point to{from.x + velocity.x * seconds, from.y + velocity.y * seconds};
    if (checker.is_free(Segment{from, to}, ObstacleScope::static_only)) {
      mover.velocity = velocity;
      mover.square.centre = to;
      mover.displacement_last_tick = {to.x - from.x, to.y - from.y};
      return;
    }
  }
  // Boxed in for this tick (a narrow gap, a corner): wait and try another heading.
  mover.velocity = random_velocity(mover.speed);
  mover.displacement_last_tick = {0, 0};
}

}  // namespace replan::experiments
