// The exact swept contact test behind the simulation's true world: during a tick the robot
// drives straight while an obstacle translates; do they touch, and when first?
//
// The obstacle moves over the whole tick, tick time s in [0, 1]; the robot's straight
// motion may take only a part [s0, s1] of it (a tick's step turns at waypoints), and its
// own parameter t in [0, 1] runs over that part. Both are linear in t, so in the obstacle's
// frame the robot's centre moves linearly too, and contact at t is that point lying in the
// obstacle's box at s0 inflated by the robot's half-size r. Per axis this reads
//   min + s0 d - r - a  <=  t (b - a - (s1 - s0) d)  <=  max + s0 d + r - a,
// sums of doubles and their products, and contact is a t in [0, 1] inside both axes'
// windows.
//
// Exactness: the sums are first rounded in doubles with a proven bound on their error, and
// the windows are intersected in intervals that contain the exact values; only when those
// intervals leave the answer in doubt (touching, or missing by a few ulps) are the windows
// intersected again in exact rationals, with r added exactly. Touching is contact (closed
// sets). The contact parameter is the exact earliest one rounded to the nearest double, so
// it may fall an ulp before the touch; the doubles certify that rounding by the quotient's
// residual in double-double arithmetic, and otherwise it is rounded from the exact rational.
#pragma once

#include <optional>

#include "geometry/exact/primitives.h"

namespace replan::geometry {

// An obstacle translating over the tick: at tick time s it is `start` moved by s * displacement.
struct MovingBox {
  Box start;
  Point displacement;
};

// The part [start, end] of the tick that a robot motion takes, in tick fractions.
struct TickInterval {
  double start = 0;
  double end = 1;
};

struct SweptContact {
  double parameter = 0;  // the earliest t in [0, 1] of contact, rounded to the nearest double
};

// Coordinates, displacement and half-size are finite, robot_half_size >= 0 and
// 0 <= during.start <= during.end <= 1. The robot's centre moves from robot_motion.source
// (t = 0, tick time during.start) to robot_motion.target (t = 1, tick time during.end);
// the contact's tick time is during.start + t (during.end - during.start).
std::optional<SweptContact> swept_contact(const Segment& robot_motion, double robot_half_size,
                                          const MovingBox& obstacle, TickInterval during = {});

inline std::optional<SweptContact> swept_contact(const Segment& robot_motion, double robot_half_size,
                                                 const Box& static_obstacle) {
  return swept_contact(robot_motion, robot_half_size, MovingBox{static_obstacle, {0, 0}});
}

}  // namespace replan::geometry
