#include "experiments/sim/robot_motion.h"

#include <catch2/catch.hpp>

using replan::experiments::drive;
using replan::geometry::Point;

TEST_CASE("a tick's drive turns at waypoints and stands still for the rest", "[motion]") {
  // 3 + 4 units of a 10-unit step: at the waypoint at 0.3 of the tick, the end at 0.7.
  const auto motion = drive({{0, 0}, {3, 0}, {3, 4}}, 10);
  CHECK(motion.times == std::vector<double>{0, 0.3, 0.7});
  const auto pieces = motion.pieces();
  REQUIRE(pieces.size() == 3);
  CHECK(pieces[0].motion.target == Point{3, 0});
  CHECK(pieces[1].start_time == 0.3);
  CHECK(pieces[2].motion.source == pieces[2].motion.target);
  CHECK(pieces[2].end_time == 1);
  CHECK(motion.end() == Point{3, 4});
}

TEST_CASE("a robot that does not move stands still all tick", "[motion]") {
  const auto pieces = drive({{2, 5}}, 7.5).pieces();
  REQUIRE(pieces.size() == 1);
  CHECK(pieces[0].motion.source == Point{2, 5});
  CHECK(pieces[0].start_time == 0);
  CHECK(pieces[0].end_time == 1);
}

TEST_CASE("a full step ends the tick without a standstill", "[motion]") {
  const auto pieces = drive({{0, 0}, {6, 8}}, 10).pieces();
  REQUIRE(pieces.size() == 1);
  CHECK(pieces[0].end_time == 1);
}
