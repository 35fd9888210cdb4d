#include "geometry/exact/swept_contact.h"

#include <CGAL/Gmpq.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

namespace replan::geometry {
namespace {

constexpr double unit_roundoff = 0x1p-53;
// The error bounds below neglect overflow and underflow, which is sound while the largest
// magnitude m of an axis's inputs, and the contact parameter, are in this range: an
// underflow then errs by 2^-1075 at most, far below the bounds, and a product that
// underflows is not split (see split_product). Other queries are answered in rationals.
constexpr double least_filtered_magnitude = 0x1p-400;
constexpr double greatest_filtered_magnitude = 0x1p400;

// One axis of a query, as given; the robot moves during [during_start, during_end].
struct AxisQuery {
  double robot_start, robot_end, box_min, box_max, box_displacement, half_size, during_start, during_end;
};

// The axis's three sums (see the header) rounded in doubles, each within `error` of its
// exact value. With m bounding |a|, |b|, |min|, |max|, |d| and r (and so |s d| for s in
// [0, 1]), each sum's roundings err by at most 10.01 u m in all, u the unit roundoff;
// `error` is 32 u m, so that a difference of two rounded sums, itself rounded, has the
// exact difference's sign once it exceeds `error`.
struct RoundedAxis {
  double low;       // box min + s0 d - r - robot start
  double high;      // box max + s0 d + r - robot start
  double velocity;  // robot end - robot start - (s1 - s0) d
  double error;
  bool filterable;
};

RoundedAxis round_axis(const AxisQuery& q) {
  const double magnitude = std::max({std::abs(q.robot_start), std::abs(q.robot_end), std::abs(q.box_min),
                                     std::abs(q.box_max), std::abs(q.box_displacement), q.half_size});
  const double shift = q.during_start * q.box_displacement;        // before the robot's motion
  const double sweep = q.during_end * q.box_displacement - shift;  // during it
  return {((q.box_min - q.half_size) - q.robot_start) + shift, ((q.box_max + q.half_size) - q.robot_start) + shift,
          (q.robot_end - q.robot_start) - sweep, 32 * unit_roundoff * magnitude,
          least_filtered_magnitude <= magnitude && magnitude <= greatest_filtered_magnitude};
}

// A closed interval known to contain an exact quantity.
struct Interval {
  double min, max;
};

enum class AxisContact { never, throughout, window, undecided };

// Over t in [0, 1], contact along one axis never holds, holds throughout, holds from entry
// to exit (both enclosed), or the doubles cannot tell.
struct AxisWindow {
  AxisContact kind;
  Interval entry{0, 0};
  Interval exit{1, 1};
};

// offset / velocity for the exact sums. With e <= 0.32 error the sums' own error and
// |velocity| > 2 error, the rounded quotient q is within
// 0.38 error (1 + |q|) / |velocity| + 1.01 u |q| of the exact one; the bound taken is over
// twice that, which absorbs the rounding of the bound itself and of q -+ bound.
Interval enclose_quotient(double offset, const RoundedAxis& axis) {
  const double q = offset / axis.velocity;
  const double bound = axis.error * (1 + std::abs(q)) / std::abs(axis.velocity) + 4 * unit_roundoff * std::abs(q);
  return {q - bound, q + bound};
}

AxisWindow enclose_window(const RoundedAxis& axis) {
  // Over t in [0, 1], t * velocity sweeps [reach_min, reach_max].
  const double reach_min = std::min(0.0, axis.velocity);
  const double reach_max = std::max(0.0, axis.velocity);
  if (axis.low - reach_max > axis.error || reach_min - axis.high > axis.error) return {AxisContact::never};
  if (reach_min - axis.low >= axis.error && axis.high - reach_max >= axis.error) return {AxisContact::throughout};
  if (std::abs(axis.velocity) <= 2 * axis.error) return {AxisContact::undecided};
  const bool forward = axis.velocity > 0;
  return {AxisContact::window, enclose_quotient(forward ? axis.low : axis.high, axis),
          enclose_quotient(forward ? axis.high : axis.low, axis)};
}

// Knuth's TwoSum: the rounding error of s = a + b, exactly.
double two_sum_error(double a, double b, double s) {
  const double b_virtual = s - a;
  const double a_virtual = s - b_virtual;
  return (a - a_virtual) + (b - b_virtual);
}

// a * b as head + tail exactly (the fma's rounding error is representable), unless the
// product underflows.
std::optional<std::pair<double, double>> split_product(double a, double b) {
  const double head = a * b;
  const bool exact = head == 0 ? a == 0 || b == 0 : std::abs(head) >= 0x1p-900;
  if (!exact) return std::nullopt;
  return std::pair{head, std::fma(a, b, -head)};
}

// A sum of doubles as head + tail: head is the terms' sum rounded in order, and the exact
// sum is within tail_error of head + tail. TwoSum recovers each addition's error exactly;
// only adding those errors up rounds, by less than count u times their magnitudes.
struct ExpandedSum {
  double head, tail, tail_error;
};

template <std::size_t count>
ExpandedSum expand(const std::array<double, count>& terms) {
  ExpandedSum sum{terms[0], 0, 0};
  for (std::size_t i = 1; i < count; ++i) {
    const double head = sum.head + terms[i];
    const double error = two_sum_error(sum.head, terms[i], head);
    sum.head = head;
    sum.tail += error;
    sum.tail_error += std::abs(error);
  }
  sum.tail_error *= count * unit_roundoff;
  return sum;
}

// The double nearest to the exact n / v, when the doubles can certify it; v's sign is
// known. q is nearest exactly when the residual n - q v is within half an ulp of q (on
// its side) times |v|. The residual is computed to within `bound` (each fma rounds once,
// the tails are off by their tail_error) and |v| is taken from below, so passing the
// comparison proves it.
std::optional<double> nearest_quotient(const ExpandedSum& n, const ExpandedSum& v) {
  const double head_quotient = n.head / v.head;
  // Exact operands: IEEE division rounds to nearest.
  if (n.tail_error == 0 && v.tail_error == 0) return head_quotient;
  const auto residual_parts = [&](double q) {
    return std::pair{std::fma(-q, v.head, n.head), std::fma(-q, v.tail, n.tail)};
  };
  const auto [first_head, first_tail] = residual_parts(head_quotient);
  const double q = head_quotient + (first_head + first_tail) / v.head;  // one Newton step
  if (!(least_filtered_magnitude <= q && q <= 1)) return std::nullopt;
  const auto [head_part, tail_part] = residual_parts(q);
  const double residual = head_part + tail_part;
  const double bound = 2 * unit_roundoff * (std::abs(head_part) + std::abs(tail_part) + std::abs(residual)) +
                       n.tail_error + std::abs(q) * v.tail_error + 0x1p-1000;  // the last for underflow
  const double least_v = (std::abs(v.head) - std::abs(v.tail) - v.tail_error) * (1 - 4 * unit_roundoff);
  const double signed_residual = v.head > 0 ? residual : -residual;
  const double half_ulp_above = (std::nextafter(q, 2.0) - q) / 2;
  const double half_ulp_below = (q - std::nextafter(q, 0.0)) / 2;
  if (signed_residual + bound <= half_ulp_above * least_v && signed_residual - bound >= -half_ulp_below * least_v) {
    return q;
  }
  return std::nullopt;
}

// The axis's entry parameter: offset / velocity, with the offset of the face met first.
std::optional<double> nearest_entry(const AxisQuery& q, bool forward) {
  const auto shift = split_product(q.during_start, q.box_displacement);
  const auto end_shift = split_product(q.during_end, q.box_displacement);
  if (!shift || !end_shift) return std::nullopt;
  const auto [shift_head, shift_tail] = *shift;
  const auto [end_head, end_tail] = *end_shift;
  const ExpandedSum offset = forward
                                 ? expand(std::array{q.box_min, -q.half_size, -q.robot_start, shift_head, shift_tail})
                                 : expand(std::array{q.box_max, q.half_size, -q.robot_start, shift_head, shift_tail});
  return nearest_quotient(
      offset, expand(std::array{q.robot_end, -q.robot_start, -end_head, -end_tail, shift_head, shift_tail}));
}

// What the doubles decided, if anything; an empty contact means none.
struct FilterVerdict {
  bool decided = false;
  std::optional<SweptContact> contact;
};

FilterVerdict filtered_swept_contact(const AxisQuery& query_x, const AxisQuery& query_y) {
  const RoundedAxis x = round_axis(query_x);
  const RoundedAxis y = round_axis(query_y);
  if (!x.filterable || !y.filterable) return {};
  const AxisWindow wx = enclose_window(x);
  const AxisWindow wy = enclose_window(y);
  if (wx.kind == AxisContact::never || wy.kind == AxisContact::never) return {true, std::nullopt};
  if (wx.kind == AxisContact::undecided || wy.kind == AxisContact::undecided) return {};
  // Contact is a t in [0, 1] after both entries and before both exits.
  if (std::max({0.0, wx.entry.min, wy.entry.min}) > std::min({1.0, wx.exit.max, wy.exit.max})) {
    return {true, std::nullopt};
  }
  if (std::max({0.0, wx.entry.max, wy.entry.max}) > std::min({1.0, wx.exit.min, wy.exit.min})) return {};
  // The earliest contact is the last of 0 and the two entries, if the intervals tell which.
  if (wx.entry.max <= 0 && wy.entry.max <= 0) return {true, SweptContact{0}};
  std::optional<double> entry;
  if (wx.kind == AxisContact::window && wx.entry.min >= std::max(0.0, wy.entry.max)) {
    entry = nearest_entry(query_x, x.velocity > 0);
  } else if (wy.kind == AxisContact::window && wy.entry.min >= std::max(0.0, wx.entry.max)) {
    entry = nearest_entry(query_y, y.velocity > 0);
  }
  if (!entry) return {};
  return {true, SweptContact{*entry}};
}

using Rational = CGAL::Gmpq;

// Narrows [entry, exit] to the t where the axis's exact window holds; false once empty.
bool clip_exactly(const AxisQuery& q, Rational& entry, Rational& exit) {
  const Rational start(q.robot_start);
  const Rational half_size(q.half_size);
  const Rational displacement(q.box_displacement);
  const Rational shift = Rational(q.during_start) * displacement;
  const Rational low = Rational(q.box_min) + shift - half_size - start;
  const Rational high = Rational(q.box_max) + shift + half_size - start;
  const Rational velocity =
      Rational(q.robot_end) - start - (Rational(q.during_end) - Rational(q.during_start)) * displacement;
  if (velocity == 0) return low <= 0 && 0 <= high;
  Rational t_low = low / velocity;
  Rational t_high = high / velocity;
  if (velocity < 0) std::swap(t_low, t_high);
  if (t_low > entry) entry = t_low;
  if (t_high < exit) exit = t_high;
  return entry <= exit;
}

// The double nearest to t >= 0: mpq_get_d truncates, so t lies in [below, its successor).
double nearest_double(const Rational& t) {
  const double below = mpq_get_d(t.mpq());
  const double above = std::nextafter(below, 2.0);
  return t - below <= Rational(above) - t ? below : above;
}

std::optional<SweptContact> exact_swept_contact(const AxisQuery& x, const AxisQuery& y) {
  Rational entry = 0;
  Rational exit = 1;
  if (!clip_exactly(x, entry, exit) || !clip_exactly(y, entry, exit)) return std::nullopt;
  return SweptContact{nearest_double(entry)};
}

}  // namespace

std::optional<SweptContact> swept_contact(const Segment& robot_motion, double robot_half_size,
                                          const MovingBox& obstacle, TickInterval during) {
  const AxisQuery x{robot_motion.source.x,   robot_motion.target.x, obstacle.start.min.x, obstacle.start.max.x,
                    obstacle.displacement.x, robot_half_size,       during.start,         during.end};
  const AxisQuery y{robot_motion.source.y,   robot_motion.target.y, obstacle.start.min.y, obstacle.start.max.y,
                    obstacle.displacement.y, robot_half_size,       during.start,         during.end};
  const FilterVerdict verdict = filtered_swept_contact(x, y);
  if (verdict.decided) return verdict.contact;
  return exact_swept_contact(x, y);
}

}  // namespace replan::geometry
