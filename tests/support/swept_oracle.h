// Independent exact answers for the swept contact test, in GMP rationals. It shares no
// code with geometry/swept_contact.cpp and uses another method: rather than intersecting
// per-axis contact windows, it places the robot's square and the obstacle's box at a time
// t and compares their faces (in doubles where a proven margin decides, exactly
// otherwise), at the times where a face of one is level with a face of the other (the ends
// of the contact interval are among them, 0 and 1) or at evenly spaced samples.
#pragma once

#include <gmpxx.h>

#include <array>
#include <optional>

#include "geometry/exact/swept_contact.h"

namespace replan::testing {

struct SweptCase {
  geometry::Segment robot_motion;
  double robot_half_size = 0;
  geometry::MovingBox obstacle;
  geometry::TickInterval during;
};

struct ContactTimes {
  mpq_class first, last;
};

class SweptOracle {
 public:
  explicit SweptOracle(const SweptCase& swept);

  // The closed interval of t in [0, 1] (the robot's parameter) at which the robot's square
  // and the obstacle's box overlap (closed sets), if any.
  std::optional<ContactTimes> contact_times() const;

  // The least k / steps, k = 0..steps, at which they overlap.
  std::optional<mpq_class> first_sampled_contact(int steps) const;

 private:
  // A face's coordinate at the robot's parameter t, at + t * rate: exactly, and truncated
  // to doubles for the filter.
  struct MovingFace {
    mpq_class at, rate;
    double rounded_at, rounded_rate;
  };
  struct Axis {
    MovingFace robot_min, robot_max, obstacle_min, obstacle_max;
  };

  static MovingFace moving_face(mpq_class at, mpq_class rate);
  // Whether face a is strictly beyond face b at t; rounded_t is t truncated.
  bool exceeds(const MovingFace& a, const MovingFace& b, const mpq_class& t, double rounded_t) const;
  bool overlap_at(const mpq_class& t, double rounded_t) const;

  std::array<Axis, 2> axes_;
  // A face's position computed in doubles from the truncated at, rate and time is within
  // 25 u M of the exact one, where M bounds every input's magnitude, so a rounded
  // difference of two beyond `margin_` = 512 u M has the exact difference's sign.
  double margin_;
};

}  // namespace replan::testing
