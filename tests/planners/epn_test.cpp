#include "planners/epn/epn.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <memory>

#include "experiments/scenario/scenario_reader.h"
#include "experiments/sim/simulation.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "support/dynamic_office.h"
#include "support/fixed_problem.h"
#include "support/planner_harness.h"
#include "support/test_scale.h"

using replan::Random;
using replan::geometry::Point;
using namespace replan::planners;

namespace {

const char* const open_map = "tests/data/maps/epn_open.rmap";

replan::geometry::Map read_open_map() {
  return replan::geometry::read_map(std::filesystem::path(REPLAN_SOURCE_DIR) / open_map);
}

// The thesis's partially known map 2, cut off after `cutoff_seconds`.
replan::experiments::Scenario partially_known_map2(double cutoff_seconds) {
  const auto scenarios = replan::experiments::read_scenarios(std::filesystem::path(REPLAN_SOURCE_DIR) /
                                                             "data/scenarios/partially-known-map2.toml");
  REQUIRE(scenarios.size() == 1);
  auto scenario = scenarios.front();
  scenario.cutoff_seconds = cutoff_seconds;
  return scenario;
}

}  // namespace

// EP/N alone cannot find feasible paths in reasonable time on the thesis's maps (section
// 3.1.1), so it is accepted on a small sparse map.
TEST_CASE("EP/N finds certified paths on a small open map", "[epn]") {
  const auto result = replan::testing::plan_on_static_map(epn_description(), open_map, 100);
  CHECK(result.uncertified == 0);
  CHECK(result.certified >= 97);
}

TEST_CASE("every individual starts again at the robot, without the waypoints it drove through", "[epn]") {
  const auto map = read_open_map();
  const auto known = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  replan::geometry::LookupCounter lookups;
  Random random(11);
  EpnNavigator navigator(replan::planners::epn_settings(replan::planners::EpnParameters{}), random);
  const WorldChanges no_changes;
  PlanningContext context{*map.start, *map.goal, known, no_changes, 0};
  navigator.seed({}, context);
  Path offered;
  for (int tick = 0; tick < 100 && offered.size() < 2; ++tick) {
    navigator.evolve(context, Budget::of_work(2000, known, lookups), random);
    offered = navigator.offer(context.robot);
  }
  REQUIRE(offered.size() >= 3);
  const std::vector<Point> before = offered.waypoints();
  // Past the first waypoint and a little beyond.
  offered.advance(replan::geometry::distance(before[0], before[1]) + 1);
  context.robot = offered.front();
  navigator.update(context, offered);

  bool followed_found = false;
  for (const auto& individual : navigator.population().individuals()) {
    CHECK(individual.path.point(0) == context.robot);
    CHECK(individual.path.point(1) != before[1]);
    followed_found = followed_found || individual.path.points() == offered.waypoints();
  }
  CHECK(followed_found);
}

TEST_CASE("a settled population costs nothing while the world and the robot stay as they are", "[epn]") {
  const auto map = read_open_map();
  const auto known = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  replan::geometry::LookupCounter lookups;
  const auto planner = replan::planners::make_planner(epn_description(), Random(12), lookups);
  const WorldChanges no_changes;
  const PlanningContext context{*map.start, *map.goal, known, no_changes, 0};
  bool settled = false;
  for (int tick = 0; tick < 200 && !settled; ++tick) {
    const auto checks = known.collision_checks();
    planner->plan(context, Budget::of_work(2000, known, lookups));
    settled = known.collision_checks() == checks;
  }
  CHECK(settled);
  CHECK(planner->path().size() >= 2);
}

TEST_CASE("EP/N reaches the goal among the thesis's moving obstacles in most runs", "[epn]") {
  const auto scenario = replan::testing::dynamic_office(60);
  int successes = 0;
  for (int run = 0; run < 10; ++run)
    successes += replan::experiments::simulate_run(scenario, epn_description(), run).success;
  CHECK(successes >= 8);
}

// Run 4 of the partially known map 2 used to end at the cutoff with the robot 7.5 units
// from where it started, driven back and forth for 300 s: a settled population has two
// feasible paths of about one cost, and after each step the other looked the better one.
// A robot that keeps to the path it follows while the population rests reaches the goal
// (map 2's start and goal are about 1200 units apart, at most 2 min of driving).
TEST_CASE("a resting population keeps the robot on the path it follows", "[epn]") {
  const auto scenario = partially_known_map2(120);
  const auto record = replan::experiments::simulate_run(scenario, epn_description(), 4);
  CHECK(record.success);
  CHECK(record.path_length < 4000);
}

// On the partially known map 2, revealed obstacles close the way the robot was taking;
// the population then converged on paths that all cross one obstacle (eq. 2.2 at 2, a
// plateau no operator leaves), and 6 of runs 0-9 ended at the cutoff with the robot
// waiting. A population that starts afresh after finding nothing feasible for long gets
// out. Map 2's start and goal are about 1200 units apart, 8 s of driving: 2 min leave
// room for many new populations, and the issue asks for the goal in most runs.
TEST_CASE("a population that finds nothing feasible for long starts afresh", "[epn]") {
  const auto scenario = partially_known_map2(120);
  const int runs = replan::testing::scaled_cases(10);
  int successes = 0;
  int restarted = 0;
  // Runs 1-9, then 0: the sanitizer build's single case is then run 1, which restarts.
  for (int i = 0; i < runs; ++i) {
    const auto record = replan::experiments::simulate_run(scenario, epn_description(), (i + 1) % 10);
    successes += record.success;
    restarted += record.restarts > 1;  // the first population counts as one
  }
  CHECK(successes >= (runs * 8 + 9) / 10);  // 8 of 10, rounded up
  CHECK(restarted >= 1);
}
