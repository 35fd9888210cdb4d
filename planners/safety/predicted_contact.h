// The velocity-obstacle question for one candidate motion of the robot (Fiorini & Shiller
// 1998): over a horizon, with every sensed obstacle moving on at its estimated velocity,
// when does the robot first touch one? A candidate lies in the velocity obstacle exactly
// when it has a contact within the horizon.
//
// Fiorini & Shiller build the velocity obstacle as a cone in velocity space for discs; here
// the robot and the obstacles are squares and the robot's candidate may follow a polyline
// (its path) rather than keep one velocity, so each candidate is tested directly: piece by
// piece, the exact swept test of the true world (geometry/exact/swept_contact.h) against
// the predicted, margin-inflated motion. Over one piece both motions are linear, which is
// what that test decides exactly, so the answer is certified for the prediction; only the
// prediction is uncertain, and the margin covers a change of course by that much.
#pragma once

#include <optional>
#include <vector>

#include "geometry/exact/primitives.h"
#include "planners/safety/obstacle_motion_estimate.h"

namespace replan::planners {

// The robot's motion over the horizon: at times[i] (horizon fractions, increasing, 0
// first) it is at points[i]; after the last it stands still.
struct TimedPolyline {
  std::vector<geometry::Point> points;
  std::vector<double> times;
};

// The earliest horizon fraction at which `robot` touches an obstacle of `obstacles`
// translating by `horizon_ticks` times its per-tick displacement, each obstacle's box
// grown by `margin` on every side; nullopt when it touches none within the horizon.
std::optional<double> earliest_predicted_contact(const TimedPolyline& robot,
                                                 const std::vector<SensedObstacle>& obstacles, double horizon_ticks,
                                                 double margin);

// The earliest tick fraction at which `robot` (its motion over the coming tick, times in
// tick fractions) touches the region an obstacle of `obstacles` may reach in the tick
// whichever way it heads: at tick fraction t its box grown on every side by t times its
// speed per tick (`unseen_speed` for one not yet seen moving) plus `margin` (a square
// containing the disc of its reach, and some). nullopt when it touches none in the tick.
std::optional<double> earliest_reachable_contact(const TimedPolyline& robot,
                                                 const std::vector<SensedObstacle>& obstacles, double unseen_speed,
                                                 double margin);

}  // namespace replan::planners
