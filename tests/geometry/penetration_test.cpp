// Penetration depths against hand-worked cases, and their collision decisions against the
// exact rational oracle (a different algorithm: slab clipping, not concave maxima).
#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include <stdexcept>

#include "geometry/collision/map_collision_checker.h"
#include "geometry/collision/penetration.h"
#include "geometry/exact/contact.h"
#include "geometry/maps/map_reader.h"
#include "support/exact_oracle.h"
#include "support/segment_cases.h"
#include "support/test_scale.h"

using namespace replan::geometry;

namespace {

// The square [10, 20]^2 (id 0) and the bar [40, 60] x [45, 46] (id 1) in a 100 x 100 map.
Map two_boxes(double half_size) {
  Map map;
  map.bounds = {{0, 0}, {100, 100}};
  map.robot_half_size = half_size;
  map.obstacles.push_back({0, {{10, 10}, {20, 20}}, ObstacleKind::static_obstacle});
  map.obstacles.push_back({1, {{40, 45}, {60, 46}}, ObstacleKind::hidden});
  return map;
}

double depth_into(const PenetrationChecker& checker, const Segment& segment, replan::geometry::ObstacleId id) {
  for (const auto& penetration : checker.penetrations(segment)) {
    if (penetration.obstacle == id) return penetration.depth;
  }
  return -1;
}

}  // namespace

TEST_CASE("penetration depth is the deepest point's distance to the box's boundary", "[penetration]") {
  const PenetrationChecker point_robot(two_boxes(0));
  // Straight through the middle of the square: its centre is 5 from every side.
  CHECK(depth_into(point_robot, {{0, 15}, {30, 15}}, 0) == 5);
  // Off-centre: the deepest points lie on y = 12, 2 from the bottom side.
  CHECK(depth_into(point_robot, {{0, 12}, {30, 12}}, 0) == 2);
  // Diagonal through the centre: the depth is still 5, reached at (15, 15).
  CHECK(depth_into(point_robot, {{5, 5}, {25, 25}}, 0) == 5);
  // Ending inside: the deepest point is the end, 3 from the left side.
  CHECK(depth_into(point_robot, {{0, 15}, {13, 15}}, 0) == 3);
  // Along an edge and through a corner: contact without depth, a collision all the same.
  CHECK(depth_into(point_robot, {{0, 10}, {30, 10}}, 0) == 0);
  CHECK(depth_into(point_robot, {{0, 40}, {40, 0}}, 0) == 0);
  // Hidden obstacles count: this is the true world. Across the bar: half its thickness.
  CHECK(depth_into(point_robot, {{50, 30}, {50, 60}}, 1) == 0.5);
  CHECK(point_robot.penetrations({{30, 30}, {35, 80}}).empty());
}

TEST_CASE("the robot's half-size inflates obstacles and shrinks the free bounds exactly", "[penetration]") {
  const PenetrationChecker robot(two_boxes(2.5));
  CHECK(depth_into(robot, {{0, 15}, {30, 15}}, 0) == 7.5);
  CHECK(depth_into(robot, {{50, 30}, {50, 60}}, 1) == 3);
  // Passing 2.5 beside the square touches its inflation.
  CHECK(depth_into(robot, {{0, 22.5}, {30, 22.5}}, 0) == 0);
  // The free bounds are (2.5, 97.5)^2: 1 beyond them, and touching them.
  CHECK(depth_into(robot, {{50, 50}, {50, 98.5}}, map_boundary_id) == 1);
  CHECK(depth_into(robot, {{50, 50}, {97.5, 50}}, map_boundary_id) == 0);
  CHECK(robot.penetrations({{30, 30}, {35, 90}}).empty());
}

TEST_CASE("penetrations collide exactly where the exact oracle says so", "[penetration][oracle]") {
  std::mt19937_64 random(77);
  std::uniform_real_distribution<double> x(0, 800), y(0, 600), size(0.5, 40);
  for (const double half_size : {0.0, 5.0, 0.3}) {
    Map map;
    map.bounds = {{0, 0}, {800, 600}};
    map.robot_half_size = half_size;
    std::vector<Box> inflated;
    for (replan::geometry::ObstacleId id = 0; id < 60; ++id) {
      const double x0 = x(random), y0 = y(random);
      const Box box{{x0, y0}, {x0 + size(random), y0 + size(random) / 4}};
      map.obstacles.push_back({id, box, ObstacleKind::static_obstacle});
      inflated.push_back(
          {{box.min.x - half_size, box.min.y - half_size}, {box.max.x + half_size, box.max.y + half_size}});
    }
    const PenetrationChecker checker(map);
    const replan::testing::ExactWorld oracle(map, true);
    replan::testing::SegmentCases cases(map.bounds, inflated, 91);
    std::size_t disagreements = 0;
    for (int i = 0; i < replan::testing::scaled_cases(2000); ++i) {
      const Segment segment = cases.next();
      const auto met = checker.penetrations(segment);
      const bool leaves =
          !(oracle.is_inside_free_bounds(segment.source) && oracle.is_inside_free_bounds(segment.target));
      const bool meets_boundary = !met.empty() && met.back().obstacle == map_boundary_id;
      bool obstacles_agree = true;
      for (const auto& box : oracle.boxes()) {
        const bool oracle_meets = replan::testing::exact_entry(segment, box).has_value();
        const bool checker_meets =
            std::any_of(met.begin(), met.end(), [&box](const auto& p) { return p.obstacle == box.id; });
        obstacles_agree = obstacles_agree && oracle_meets == checker_meets;
      }
      if (!obstacles_agree || leaves != meets_boundary) ++disagreements;
    }
    INFO("half-size " << half_size);
    CHECK(disagreements == 0);
  }
}

TEST_CASE("on the thesis maps, what collides agrees with the certified checker", "[penetration]") {
  const Map map = replan::geometry::read_map(std::string(REPLAN_SOURCE_DIR) + "/data/maps/800.rmap");
  const auto checker = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  const PenetrationChecker penetration(map);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> x(0, 800), y(0, 600);
  for (int i = 0; i < replan::testing::scaled_cases(200); ++i) {
    const Segment segment{{x(random), y(random)}, {x(random), y(random)}};
    // Integer maps inflate exactly, so the certified checker is exact here too.
    REQUIRE(penetration.penetrations(segment).empty() == checker.is_free(segment));
  }
}

TEST_CASE("penetration refuses coordinates a rational cannot hold", "[penetration]") {
  replan::geometry::Map map;
  map.bounds = {{0, 0}, {std::numeric_limits<double>::infinity(), 10}};
  CHECK_THROWS_AS(replan::geometry::PenetrationChecker(map), std::invalid_argument);
  map.bounds = {{0, 0}, {10, 10}};
  const replan::geometry::PenetrationChecker checker(map);
  CHECK_THROWS_AS(checker.penetrations({{1, 1}, {std::numeric_limits<double>::infinity(), 1}}), std::invalid_argument);
}
