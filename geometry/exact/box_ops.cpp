#include "geometry/exact/box_ops.h"

#include <cmath>
#include <limits>

namespace replan::geometry {

namespace {

// Knuth's TwoSum: s + error == a + b exactly, for any doubles without overflow.
double two_sum_error(double a, double b, double s) {
  const double bv = s - a;
  const double av = s - bv;
  return (a - av) + (b - bv);
}

}  // namespace

double add_rounding_up(double a, double b) {
  const double s = a + b;
  return two_sum_error(a, b, s) > 0 ? std::nextafter(s, std::numeric_limits<double>::infinity()) : s;
}

double subtract_rounding_down(double a, double b) {
  const double s = a - b;
  return two_sum_error(a, -b, s) < 0 ? std::nextafter(s, -std::numeric_limits<double>::infinity()) : s;
}

Box inflate(const Box& box, double half_size) {
  return {{subtract_rounding_down(box.min.x, half_size), subtract_rounding_down(box.min.y, half_size)},
          {add_rounding_up(box.max.x, half_size), add_rounding_up(box.max.y, half_size)}};
}

Box deflate(const Box& box, double half_size) {
  // Rounding inward: min + r rounded up, max - r rounded down.
  return {{add_rounding_up(box.min.x, half_size), add_rounding_up(box.min.y, half_size)},
          {subtract_rounding_down(box.max.x, half_size), subtract_rounding_down(box.max.y, half_size)}};
}

}  // namespace replan::geometry
