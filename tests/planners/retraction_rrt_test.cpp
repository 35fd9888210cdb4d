#include "planners/rrt/retraction_rrt.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "experiments/sim/simulation.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "planners/rrt/retraction.h"
#include "planners/rrt/rrt.h"
#include "support/dynamic_office.h"
#include "support/fixed_problem.h"
#include "support/planner_harness.h"

using namespace replan::geometry;
using namespace replan::planners;
using namespace replan::testing;

TEST_CASE("rrrt finds certified paths on both thesis maps", "[rrrt]") {
  for (const std::string map : {"data/maps/office.rmap", "data/maps/800.rmap"}) {
    const auto result = replan::testing::plan_on_static_map(retraction_rrt_description(), map, 100);
    INFO(map);
    CHECK(result.uncertified == 0);
    CHECK(result.certified >= 97);
  }
}

namespace {

// Just outside `face` by the retraction margin, in `direction`.
bool just_outside(double coordinate, double face, double direction) {
  const double off = (coordinate - face) * direction;
  return off > 0 && off <= retraction_margin * std::max(1.0, std::abs(face));
}

}  // namespace

TEST_CASE("a sample inside a box is retracted to the nearest face point, which is free", "[rrrt]") {
  // The box [40, 60]^2 inflated by the robot's half-size 5: [35, 65]^2.
  CollisionChecker known(Box{{0, 0}, {100, 100}}, 5);
  known.add_static(Obstacle{0, Box{{40, 40}, {60, 60}}});
  const Box inflated = known.static_obstacles().boxes().front().box;
  REQUIRE(inflated == Box{{35, 35}, {65, 65}});

  // Met on the left face, nearest to the left face: straight there, no corner.
  const auto left = retraction_path(inflated, {35, 45}, {38, 52}, known.free_bounds());
  REQUIRE(left.size() == 1);
  CHECK(just_outside(left[0].x, 35, -1));
  CHECK(left[0].y == 52);
  CHECK(known.is_free(left[0]));

  // Met on the top face, nearest to the right face: round the top-right corner.
  const auto right = retraction_path(inflated, {50, 35}, {61, 47}, known.free_bounds());
  REQUIRE(right.size() == 2);
  CHECK(just_outside(right[0].x, 65, 1));
  CHECK(just_outside(right[0].y, 35, -1));
  CHECK(just_outside(right[1].x, 65, 1));
  CHECK(right[1].y == 47);
  for (const Point point : right) CHECK(known.is_free(point));

  // The nearest face of a sample near the bottom.
  const auto bottom = retraction_path(inflated, {35, 60}, {50.25, 63}, known.free_bounds());
  REQUIRE_FALSE(bottom.empty());
  CHECK(bottom.back().x == 50.25);
  CHECK(just_outside(bottom.back().y, 65, 1));
}

TEST_CASE("a free sample behind a box is retracted round it, the shorter way, inside the map", "[rrrt]") {
  // Point robot: the boxes are the obstacles themselves.
  CollisionChecker known(Box{{0, 0}, {100, 100}}, 0);
  const Box block{{40, 30}, {60, 50}};
  // From the middle of the left face towards a sample level with it behind the box: both
  // ways are as long; the clockwise one goes over the top.
  const auto over = retraction_path(block, {40, 40}, {80, 40}, known.free_bounds());
  REQUIRE(over.size() == 3);
  CHECK((just_outside(over[0].x, 40, -1) && just_outside(over[0].y, 30, -1)));
  CHECK((just_outside(over[1].x, 60, 1) && just_outside(over[1].y, 30, -1)));
  CHECK((just_outside(over[2].x, 60, 1) && over[2].y == 40));
  // Towards a sample below right, the shorter way is under the box.
  const auto under = retraction_path(block, {40, 45}, {70, 48}, known.free_bounds());
  REQUIRE(under.size() == 3);
  CHECK((just_outside(under[0].x, 40, -1) && just_outside(under[0].y, 50, 1)));
  CHECK((just_outside(under[1].x, 60, 1) && just_outside(under[1].y, 50, 1)));
  CHECK((just_outside(under[2].x, 60, 1) && under[2].y == 48));

  // A box on the map's top edge: the way over it leaves the map, so the way is under it.
  const Box on_edge{{40, 0}, {60, 30}};
  const auto round = retraction_path(on_edge, {40, 10}, {80, 10}, known.free_bounds());
  REQUIRE(round.size() == 3);
  CHECK((just_outside(round[0].x, 40, -1) && just_outside(round[0].y, 30, 1)));
  CHECK((just_outside(round[1].x, 60, 1) && just_outside(round[1].y, 30, 1)));
  CHECK((just_outside(round[2].x, 60, 1) && round[2].y == 10));
  // A box spanning the map's height cannot be gone round.
  CHECK(retraction_path(Box{{40, 0}, {60, 100}}, {40, 50}, {80, 50}, known.free_bounds()).empty());
}

TEST_CASE("rrrt crosses a narrow passage with fewer iterations and checks than rrt", "[rrrt]") {
  const auto map =
      replan::geometry::read_map(std::filesystem::path(REPLAN_SOURCE_DIR) / "tests/data/worlds/narrow_gap.rmap");
  const int seeds = 50;
  double rrt_lookups = 0, rrrt_lookups = 0, rrt_checks = 0, rrrt_checks = 0;
  for (std::uint64_t seed = 0; seed < seeds; ++seed) {
    for (const bool retracting : {false, true}) {
      const CollisionChecker known =
          replan::geometry::make_collision_checker(map, replan::geometry::HiddenObstacles::included);
      LookupCounter lookups;
      const auto planner = make_planner(retracting ? retraction_rrt_description() : rrt_description(), lookups, seed);
      const WorldChanges no_changes;
      const PlanningContext context{*map.start, *map.goal, known, no_changes, 0};
      REQUIRE(plan_until_path(*planner, context, lookups, 10'000));
      // One look-up per rrt iteration, at least one per rrrt iteration (one per extension):
      // rrrt's count bounds its iterations from above.
      (retracting ? rrrt_lookups : rrt_lookups) += static_cast<double>(lookups.lookups) / seeds;
      (retracting ? rrrt_checks : rrt_checks) += static_cast<double>(known.collision_checks()) / seeds;
    }
  }
  INFO("iterations: rrt " << rrt_lookups << ", rrrt " << rrrt_lookups);
  INFO("collision checks: rrt " << rrt_checks << ", rrrt " << rrrt_checks);
  CHECK(rrrt_lookups < rrt_lookups);
  CHECK(rrrt_checks < rrt_checks);
}

TEST_CASE("rrrt reaches the goal among the moving obstacles of map 1", "[rrrt]") {
  const auto scenario = replan::testing::dynamic_office(60);
  int successes = 0;
  for (int run = 0; run < 10; ++run) {
    successes += replan::experiments::simulate_run(scenario, retraction_rrt_description(), run).success;
  }
  CHECK(successes >= 8);
}
