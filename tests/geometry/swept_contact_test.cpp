// The exact swept contact test: hand-worked motions, misses by one ulp that fool floating
// point, and agreement with the exact rational oracle (face-meeting times and fine
// sampling) on random motions biased towards touching.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include "geometry/exact/swept_contact.h"
#include "support/swept_oracle.h"
#include "support/test_scale.h"

using namespace replan::geometry;
using namespace replan::testing;

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

std::optional<double> contact_parameter(const SweptCase& swept) {
  const auto contact = swept_contact(swept.robot_motion, swept.robot_half_size, swept.obstacle, swept.during);
  if (!contact) return std::nullopt;
  return contact->parameter;
}

// True iff no double is nearer to t than `parameter`.
bool is_nearest_double(double parameter, const mpq_class& t) {
  const mpq_class error = abs(mpq_class(parameter) - t);
  return error <= abs(mpq_class(std::nextafter(parameter, -infinity)) - t) &&
         error <= abs(mpq_class(std::nextafter(parameter, infinity)) - t);
}

std::string describe(const SweptCase& s) {
  char text[512];
  const Box& b = s.obstacle.start;
  std::snprintf(text, sizeof text,
                "robot (%a, %a) -> (%a, %a) during [%a, %a], r %a; box (%a, %a)-(%a, %a) moving (%a, %a)",
                s.robot_motion.source.x, s.robot_motion.source.y, s.robot_motion.target.x, s.robot_motion.target.y,
                s.during.start, s.during.end, s.robot_half_size, b.min.x, b.min.y, b.max.x, b.max.y,
                s.obstacle.displacement.x, s.obstacle.displacement.y);
  return text;
}

// Random motions, most of them degenerate: integer lattices, touches built exactly at
// dyadic times, near touches a few ulps either side with long mantissas, and tick-sized
// motions of the simulation; the robot moves over the whole tick or a part of it.
class RandomSweptCases {
 public:
  explicit RandomSweptCases(std::uint64_t seed) : random_(seed) {}

  SweptCase next() {
    switch (pick(0, 5)) {
      case 0:
        return lattice(dyadic_part_of_tick());
      case 1:
        return touching_at_dyadic_time(dyadic_part_of_tick());
      case 2:
        return near_touch_with_long_mantissas(any_part_of_tick());
      case 3:
        return near_touch_with_large_terms(any_part_of_tick());
      default:
        return tick_sized(any_part_of_tick());
    }
  }

 private:
  int pick(int low, int high) { return std::uniform_int_distribution<int>(low, high)(random_); }
  double uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(random_); }
  double quarters(int range) { return pick(-4 * range, 4 * range) / 4.0; }
  Point direction(double length) {
    const double angle = uniform(0, 2 * std::numbers::pi);
    return {length * std::cos(angle), length * std::sin(angle)};
  }
  // Half the time the whole tick, else a part with ends at quarters or anywhere.
  TickInterval dyadic_part_of_tick() {
    if (pick(0, 1) == 0) return {};
    const double s0 = pick(0, 4) / 4.0, s1 = pick(0, 4) / 4.0;
    return {std::min(s0, s1), std::max(s0, s1)};
  }
  TickInterval any_part_of_tick() {
    if (pick(0, 1) == 0) return dyadic_part_of_tick();
    const double s0 = uniform(0, 1), s1 = uniform(0, 1);
    return {std::min(s0, s1), std::max(s0, s1)};
  }

  SweptCase lattice(TickInterval during) {
    const Point a{static_cast<double>(pick(-6, 6)), static_cast<double>(pick(-6, 6))};
    const Point b = pick(0, 2) == 0 ? a : Point{static_cast<double>(pick(-6, 6)), static_cast<double>(pick(-6, 6))};
    const Point min{static_cast<double>(pick(-6, 6)), static_cast<double>(pick(-6, 6))};
    const Box box{min, {min.x + pick(0, 4), min.y + pick(0, 4)}};
    const Point d =
        pick(0, 2) == 0 ? Point{} : Point{static_cast<double>(pick(-6, 6)), static_cast<double>(pick(-6, 6))};
    const double half_sizes[] = {0, 0.5, 1, 2};
    return {{a, b}, half_sizes[pick(0, 3)], {box, d}, during};
  }

  // The start box inflated by r has `p` on its low face, on its high face or inside, along
  // one axis; sizes are drawn by `size`.
  template <typename Size>
  std::pair<double, double> inflated_side_around(double p, Size size) {
    switch (pick(0, 2)) {
      case 0:
        return {p, p + size()};
      case 1:
        return {p - size(), p};
      default:
        return {p - size(), p + size()};
    }
  }

  // Builds the obstacle so that, in its frame, the robot's centre at its parameter t is on
  // a face or corner of the inflated start box (exactly when the arithmetic is exact).
  template <typename Size>
  MovingBox touching(Point a, Point b, Point d, double r, double t, TickInterval during, Size size) {
    const double s = during.start + t * (during.end - during.start);
    const Point p{a.x + t * (b.x - a.x) - s * d.x, a.y + t * (b.y - a.y) - s * d.y};
    const auto [low_x, high_x] = inflated_side_around(p.x, size);
    const auto [low_y, high_y] = inflated_side_around(p.y, size);
    // The inflated box is at least 2r wide, so the box itself is not inverted.
    return {{{low_x + r, low_y + r}, {std::max(high_x - r, low_x + r), std::max(high_y - r, low_y + r)}}, d};
  }

  SweptCase touching_at_dyadic_time(TickInterval during) {
    const Point a{quarters(8), quarters(8)};
    const Point b = pick(0, 3) == 0 ? a : Point{quarters(8), quarters(8)};
    const Point d = pick(0, 3) == 0 ? Point{} : Point{quarters(8), quarters(8)};
    const double half_sizes[] = {0, 0.25, 0.5, 1};
    const double r = half_sizes[pick(0, 3)];
    const double t = pick(0, 4) / 4.0;
    return {{a, b}, r, touching(a, b, d, r, t, during, [&] { return pick(0, 16) / 4.0 + 2 * r; }), during};
  }

  // A few ulps either way of a rounded touch: exact answers differ from rounded ones here.
  MovingBox nudged(MovingBox obstacle) {
    for (double* coordinate :
         {&obstacle.start.min.x, &obstacle.start.min.y, &obstacle.start.max.x, &obstacle.start.max.y}) {
      for (int k = pick(-2, 2); k != 0; k += k > 0 ? -1 : 1) *coordinate = std::nextafter(*coordinate, k * infinity);
    }
    obstacle.start.max = {std::max(obstacle.start.min.x, obstacle.start.max.x),
                          std::max(obstacle.start.min.y, obstacle.start.max.y)};
    return obstacle;
  }

  SweptCase near_touch_with_long_mantissas(TickInterval during) {
    const Point a{uniform(0, 800), uniform(0, 600)};
    const Point step = direction(uniform(0, 10));
    const Point b{a.x + step.x, a.y + step.y};
    const Point d = pick(0, 3) == 0 ? Point{} : direction(uniform(0, 5));
    const double half_sizes[] = {0, 0.1, 0.35, 2.5, uniform(0, 5)};
    const double r = half_sizes[pick(0, 4)];
    const double times[] = {0, 1, uniform(0, 1), uniform(0, 1)};
    const auto size = [&] { return uniform(0, 12) + 2 * r; };
    return {{a, b}, r, nudged(touching(a, b, d, r, times[pick(0, 3)], during, size)), during};
  }

  // Every term of the sums as large as the coordinates, so that their rounding errors come
  // near the worst case the filter allows for.
  SweptCase near_touch_with_large_terms(TickInterval during) {
    const Point a{uniform(-1000, 1000), uniform(-1000, 1000)};
    const Point b{uniform(-1000, 1000), uniform(-1000, 1000)};
    const Point d{uniform(-1000, 1000), uniform(-1000, 1000)};
    const double r = uniform(0, 1000);
    const auto size = [&] { return uniform(0, 1000) + 2 * r; };
    return {{a, b}, r, nudged(touching(a, b, d, r, uniform(0, 1), during, size)), during};
  }

  SweptCase tick_sized(TickInterval during) {
    const Point a{uniform(0, 800), uniform(0, 600)};
    const Point step = direction(7.5);
    const Point centre{a.x + uniform(-20, 20), a.y + uniform(-20, 20)};
    const double half_sizes[] = {0, 2.5, 5};
    return {{a, {a.x + step.x, a.y + step.y}},
            half_sizes[pick(0, 2)],
            {{{centre.x - 5, centre.y - 5}, {centre.x + 5, centre.y + 5}}, direction(uniform(0, 8))},
            during};
  }

  std::mt19937_64 random_;
};

}  // namespace

TEST_CASE("Head-on motions meet when the gap closes", "[swept]") {
  SECTION("towards a static obstacle: the inflated face x = 4 is reached at 4 / 10") {
    const auto contact = swept_contact({{0, 0}, {10, 0}}, 1, Box{{5, -1}, {7, 1}});
    REQUIRE(contact);
    CHECK(contact->parameter == 0.4);
  }
  SECTION("both moving: the gap of 18 closes at 20 a tick") {
    const auto contact = swept_contact({{0, 0}, {10, 0}}, 1, MovingBox{{{20, -1}, {22, 1}}, {-10, 0}});
    REQUIRE(contact);
    CHECK(contact->parameter == 0.95);
  }
}

TEST_CASE("Crossing paths whose corners touch at one instant are in contact at that instant", "[swept]") {
  // In the obstacle's frame the robot's centre runs along y = x and meets the inflated box
  // [5, 9] x [1, 5] only at its corner (5, 5), at t = 1/2: the squares share one corner.
  const Segment robot{{0, 0}, {10, 0}};
  const Point up{0, -10};
  SECTION("exactly") {
    const auto contact = swept_contact(robot, 1, MovingBox{{{6, 2}, {8, 4}}, up});
    REQUIRE(contact);
    CHECK(contact->parameter == 0.5);
  }
  SECTION("one ulp further right, the corners pass without touching") {
    CHECK_FALSE(swept_contact(robot, 1, MovingBox{{{std::nextafter(6.0, 7.0), 2}, {8, 4}}, up}));
  }
  SECTION("one ulp further left, they touch over an instant just before 1/2") {
    const double left = std::nextafter(6.0, 5.0);
    const auto contact = swept_contact(robot, 1, MovingBox{{{left, 2}, {8, 4}}, up});
    REQUIRE(contact);
    CHECK(contact->parameter < 0.5);
    CHECK(is_nearest_double(contact->parameter, (mpq_class(left) - 1) / 10));
  }
}

TEST_CASE("Parallel motion at exactly touching distance is contact", "[swept]") {
  const Segment robot{{0, 0}, {10, 0}};
  SECTION("side by side from the start: contact at 0") {
    const auto contact = swept_contact(robot, 1, MovingBox{{{0, 1}, {10, 3}}, {10, 0}});
    REQUIRE(contact);
    CHECK(contact->parameter == 0);
  }
  SECTION("one ulp apart: no contact") {
    CHECK_FALSE(swept_contact(robot, 1, MovingBox{{{0, std::nextafter(1.0, 2.0)}, {10, 3}}, {10, 0}}));
  }
  SECTION("level with the robot's side but always ahead of it: no contact") {
    CHECK_FALSE(swept_contact(robot, 1, MovingBox{{{20, 1}, {22, 3}}, {5, 0}}));
  }
  SECTION("a static wall along the robot's side: contact at 0") {
    const auto contact = swept_contact(robot, 1, Box{{-5, -3}, {20, -1}});
    REQUIRE(contact);
    CHECK(contact->parameter == 0);
  }
}

TEST_CASE("An obstacle overtaking the robot from behind meets it", "[swept]") {
  // The box's front -8 + 20 t reaches the robot's back 5 t - 1 at t = 7/15.
  const auto contact = swept_contact({{0, 0}, {5, 0}}, 1, MovingBox{{{-10, -1}, {-8, 1}}, {20, 0}});
  REQUIRE(contact);
  CHECK(contact->parameter == 7.0 / 15.0);
  CHECK(is_nearest_double(contact->parameter, mpq_class(7, 15)));
}

TEST_CASE("Either may stand still", "[swept]") {
  const Segment still_robot{{0, 0}, {0, 0}};
  SECTION("an obstacle runs into a robot standing still") {
    const auto contact = swept_contact(still_robot, 1, MovingBox{{{5, 0}, {7, 2}}, {-10, 0}});
    REQUIRE(contact);
    CHECK(contact->parameter == 0.4);
  }
  SECTION("neither moves: apart, touching, overlapping") {
    CHECK_FALSE(swept_contact(still_robot, 1, Box{{1.5, 0}, {3, 1}}));
    const auto touching = swept_contact(still_robot, 1, Box{{1, 1}, {3, 3}});
    REQUIRE(touching);
    CHECK(touching->parameter == 0);
    const auto overlapping = swept_contact(still_robot, 1, Box{{-3, -3}, {3, 3}});
    REQUIRE(overlapping);
    CHECK(overlapping->parameter == 0);
  }
  SECTION("the static overload is a box that does not move") {
    const Segment robot{{0.1, 0.2}, {7.3, 5.9}};
    const Box box{{3.3, 2.7}, {4.1, 3.05}};
    const auto fixed = swept_contact(robot, 0.35, box);
    const auto unmoving = swept_contact(robot, 0.35, MovingBox{box, {0, 0}});
    REQUIRE(fixed);
    REQUIRE(unmoving);
    CHECK(fixed->parameter == unmoving->parameter);
  }
}

TEST_CASE("A robot starting in contact is in contact at 0; one arriving at the end, at 1", "[swept]") {
  SECTION("overlapping, moving away") {
    const auto contact = swept_contact({{0, 0}, {-10, 0}}, 1, MovingBox{{{0, 0}, {2, 2}}, {3, 0}});
    REQUIRE(contact);
    CHECK(contact->parameter == 0);
  }
  SECTION("touching at a corner, moving away") {
    const auto contact = swept_contact({{0, 0}, {-10, -10}}, 1, Box{{1, 1}, {2, 2}});
    REQUIRE(contact);
    CHECK(contact->parameter == 0);
  }
  SECTION("touching only at the end of the tick") {
    const auto contact = swept_contact({{0, 0}, {3, 0}}, 1, Box{{4, -1}, {6, 1}});
    REQUIRE(contact);
    CHECK(contact->parameter == 1);
  }
}

TEST_CASE("Misses by one ulp that fool floating point are misses", "[swept]") {
  SECTION("the relative end point b - d rounds onto the obstacle's face") {
    // The robot ends at 0.3 while the box's face comes back by 0.1 from 0.4: in doubles
    // 0.3 + 0.1 == 0.4, but exactly the face stays 3e-17 ahead.
    const double b = 0.3, d = -0.1, face = 0.4;
    REQUIRE(b - d == face);
    REQUIRE(mpq_class(b) - mpq_class(d) < mpq_class(face));
    CHECK_FALSE(swept_contact({{0, 0}, {b, 0}}, 0, MovingBox{{{face, -1}, {1, 1}}, {d, 0}}));
    // The face one ulp nearer is met, within the last ulps of the tick.
    const double nearer = std::nextafter(face, 0.0);
    const auto contact = swept_contact({{0, 0}, {b, 0}}, 0, MovingBox{{{nearer, -1}, {1, 1}}, {d, 0}});
    REQUIRE(contact);
    CHECK(is_nearest_double(contact->parameter, mpq_class(nearer) / (mpq_class(b) - mpq_class(d))));
  }
  SECTION("the inflated face min - r rounds onto the robot") {
    // A half-size whose subtraction from 3 rounds down: the robot stopping at the rounded
    // face stops short of the exact one.
    double r = 0.1;
    while (mpq_class(3.0 - r) >= mpq_class(3) - mpq_class(r)) r = std::nextafter(r, 1.0);
    const double rounded_face = 3.0 - r;
    CHECK_FALSE(swept_contact({{rounded_face - 5, 0}, {rounded_face, 0}}, r, Box{{3, -1}, {4, 1}}));
    CHECK_FALSE(swept_contact({{rounded_face, 0}, {rounded_face, 0}}, r, Box{{3, -1}, {4, 1}}));
    const auto contact =
        swept_contact({{rounded_face, 0}, {rounded_face, 0}}, r, MovingBox{{{3, -1}, {4, 1}}, {-1, 0}});
    REQUIRE(contact);
    CHECK(contact->parameter > 0);
    CHECK(is_nearest_double(contact->parameter, mpq_class(3) - mpq_class(r) - mpq_class(rounded_face)));
  }
}

TEST_CASE("Rounding errors near the worst case do not fool the doubles", "[swept]") {
  // Found by search: exactly, the robot's front reaches the box's face within the tick
  // (b is the least double with min - r <= b - d), but the sums rounded in doubles put
  // the face 4 u m beyond the robot's reach, m = |b| being the largest input.
  const double a = -0x1.0004d6a86fcf8p+10, b = 0x1.000eb8ab5b9f9p+10;
  const double min = 0x1.9495e32cd1962p+9, r = 0x1.de44f209017fep+8, d = 0x1.5aaa072e6668fp+9;
  REQUIRE(mpq_class(min) - mpq_class(r) <= mpq_class(b) - mpq_class(d));
  REQUIRE(((min - r) - a) - ((b - a) - d) > 3.9 * 0x1p-53 * b);
  const auto contact = swept_contact({{a, 0}, {b, 0}}, r, MovingBox{{{min, -1}, {min + 10, 1}}, {d, 0}});
  REQUIRE(contact);
  const mpq_class exact = (mpq_class(min) - mpq_class(r) - mpq_class(a)) / (mpq_class(b) - mpq_class(a) - mpq_class(d));
  CHECK(is_nearest_double(contact->parameter, exact));
}

TEST_CASE("A robot moving during part of the tick meets the obstacle where it is then", "[swept]") {
  // The obstacle crosses the robot's line y = 0 downwards over the whole tick, overlapping
  // it in y for tick times [0.4, 0.6]; the robot's square covers the box's x range [4, 6]
  // while its centre is in [3, 7].
  const Segment robot{{0, 0}, {10, 0}};
  const MovingBox crossing{{{4, -11}, {6, -9}}, {0, 20}};
  SECTION("over the whole tick: from tick time 0.4, when the robot is at x = 4") {
    const auto contact = swept_contact(robot, 1, crossing);
    REQUIRE(contact);
    CHECK(contact->parameter == 0.4);
  }
  SECTION("over the first half: past before the obstacle arrives") {
    CHECK_FALSE(swept_contact(robot, 1, crossing, {0, 0.5}));
  }
  SECTION("over the second half: arriving after it has gone") {
    CHECK_FALSE(swept_contact(robot, 1, crossing, {0.5, 1}));
  }
  SECTION("over the middle half: at tick time 0.4, the robot's parameter 0.3") {
    const auto contact = swept_contact(robot, 1, crossing, {0.25, 0.75});
    REQUIRE(contact);
    CHECK(contact->parameter == 0.3);
  }
  SECTION("standing still for the rest of the tick from 0.5, it is hit at tick time 0.7") {
    const auto contact = swept_contact({{0, 0}, {0, 0}}, 1, MovingBox{{{8, 0}, {10, 2}}, {-10, 0}}, {0.5, 1});
    REQUIRE(contact);
    CHECK(contact->parameter == 0.4);
  }
}

TEST_CASE("Huge and tiny coordinates are answered exactly too", "[swept]") {
  // The head-on case scaled by powers of two, beyond the range the doubles' bounds cover.
  for (const double scale : {0x1p600, 0x1p-600}) {
    const auto contact =
        swept_contact({{0, 0}, {10 * scale, 0}}, scale, MovingBox{{{5 * scale, -scale}, {7 * scale, scale}}, {0, 0}});
    REQUIRE(contact);
    CHECK(contact->parameter == 0.4);
    CHECK_FALSE(swept_contact({{0, 0}, {10 * scale, 0}}, scale,
                              MovingBox{{{5 * scale, 2.5 * scale}, {7 * scale, 3 * scale}}, {0, 0}}));
  }
}

TEST_CASE("A contact time a hair from a tie between two doubles rounds to the nearer", "[swept]") {
  // Exactly, the velocity is 2 and the offset 1 + 2^-53 + 2^-105 - 2^-200, so the contact
  // time is 2^-106 - 2^-201 above the midpoint of 1/2 and its successor.
  const double a = -(0x1p-53 + 0x1p-105);
  const auto contact = swept_contact({{a, 0}, {2, 0}}, 0x1p-200, MovingBox{{{1, -1}, {3, 1}}, {-a, 0}});
  REQUIRE(contact);
  CHECK(contact->parameter == 0.5 + 0x1p-53);
}

TEST_CASE("The swept test agrees with the exact oracle on random motions", "[swept]") {
  constexpr int cases = replan::testing::scaled_cases(120000);
  constexpr int samples = 64;  // a power of two, so each sampled time is a double
  RandomSweptCases random(20240611);
  int wrong = 0, contacts = 0, single_instants = 0, at_start = 0, inexact_times = 0, sampled_misses = 0;
  std::string first_wrong;
  for (int i = 0; i < cases; ++i) {
    const SweptCase swept = random.next();
    const auto found = contact_parameter(swept);
    const SweptOracle oracle(swept);
    const auto exact = oracle.contact_times();
    const auto sampled = oracle.first_sampled_contact(samples);
    bool right = found.has_value() == exact.has_value();
    if (right && exact) right = is_nearest_double(*found, exact->first);
    if (sampled) right = right && found && mpq_class(*found) <= *sampled;
    if (!right && wrong++ == 0) first_wrong = describe(swept);
    if (!exact) continue;
    ++contacts;
    if (exact->first == exact->last) ++single_instants;
    if (exact->first == 0) ++at_start;
    if (mpq_class(exact->first.get_d()) != exact->first) ++inexact_times;
    if (!sampled) ++sampled_misses;
  }
  INFO("first disagreement: " << first_wrong);
  CHECK(wrong == 0);
  // The cases are the degenerate ones they are meant to be.
  INFO(contacts << " contacts: " << single_instants << " at one instant, " << at_start << " at the start, "
                << inexact_times << " at times that are not doubles, " << sampled_misses << " between samples");
  CHECK(contacts > cases / 5);
  CHECK(contacts < cases * 4 / 5);
  CHECK(single_instants > cases / 100);
  CHECK(at_start > cases / 100);
  CHECK(inexact_times > cases / 100);
  CHECK(sampled_misses > cases / 100);
}
