#include "planners/drrt/drrt.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "experiments/sim/simulation.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "planners/catalogue/planner_catalogue.h"
#include "support/dynamic_office.h"
#include "support/exact_oracle.h"
#include "support/fixed_problem.h"
#include "support/planner_harness.h"
#include "support/test_files.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;
using replan::testing::plan_until_path;

using replan::test_support::source;

namespace {

bool reaches(const Path& path, Point start, Point goal) {
  return path.size() >= 2 && path.front() == start && path.back() == goal;
}

// The point `fraction` of the way along the path.
Point along(const Path& path, double fraction) {
  double remaining = fraction * path.length();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Point a = path.waypoints()[i - 1];
    const Point b = path.waypoints()[i];
    const double leg = replan::geometry::distance(a, b);
    if (remaining <= leg) return {a.x + (b.x - a.x) * remaining / leg, a.y + (b.y - a.y) * remaining / leg};
    remaining -= leg;
  }
  return path.back();
}

struct Repair {
  bool repaired = false;
  std::uint64_t collision_checks = 0;  // from the obstacle's appearance to the new path
};

// The robot, held at the start of map 1, plans a path; then an 8 x 8 obstacle appears
// half-way along it, and the planner works until it offers a path round it.
Repair repair_after_obstacle(const PlannerDescription& planner, int seed) {
  Map map = replan::geometry::read_map(source("data/maps/office.rmap"));
  auto known = replan::geometry::make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  replan::geometry::LookupCounter lookups;
  const auto planning =
      replan::planners::make_planner(planner, Random::stream({0xd227, static_cast<std::uint64_t>(seed)}), lookups);
  const Point start = *map.start;
  const Point goal = *map.goal;
  const WorldChanges no_changes;
  const PlanningContext unchanged{start, goal, known, no_changes, 0};
  REQUIRE(plan_until_path(*planning, unchanged, lookups, 100));

  const Point centre = along(planning->path(), 0.5);
  const Obstacle block{static_cast<replan::geometry::ObstacleId>(map.obstacles.size()),
                       Box{{centre.x - 4, centre.y - 4}, {centre.x + 4, centre.y + 4}}};
  map.obstacles.push_back(block);
  known.add_static(block);
  WorldChanges appeared;
  appeared.appeared.push_back(block);
  const std::uint64_t checks_before = known.collision_checks();
  planning->plan(PlanningContext{start, goal, known, appeared, 0.05}, Budget::of_work(2000, known, lookups));
  if (!reaches(planning->path(), start, goal)) plan_until_path(*planning, unchanged, lookups, 200);
  Repair repair;
  repair.collision_checks = known.collision_checks() - checks_before;
  const replan::testing::ExactWorld oracle(map, true);
  const Path& path = planning->path();
  repair.repaired = reaches(path, start, goal);
  for (std::size_t i = 1; repair.repaired && i < path.size(); ++i) {
    repair.repaired = oracle.is_free({path.waypoints()[i - 1], path.waypoints()[i]});
  }
  return repair;
}

}  // namespace

TEST_CASE("DRRT finds certified paths on both thesis maps", "[drrt]") {
  for (const PlannerDescription& planner : {drrt_adv_description(), drrt_noadv_description()}) {
    for (const std::string map : {"data/maps/office.rmap", "data/maps/800.rmap"}) {
      const auto result = replan::testing::plan_on_static_map(planner, map, 100);
      INFO(planner.name << " on " << map);
      CHECK(result.uncertified == 0);
      CHECK(result.certified >= 97);
    }
  }
}

TEST_CASE("DRRT repairs a path an obstacle cuts with fewer checks than replanning from scratch", "[drrt]") {
  const PlannerDescription& from_scratch = *replan::planners::find_planner("rrt-connect");
  const PlannerDescription drrt = drrt_noadv_description();
  constexpr int seeds = 30;
  std::uint64_t drrt_checks = 0;
  std::uint64_t scratch_checks = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    INFO("seed " << seed);
    const Repair repaired = repair_after_obstacle(drrt, seed);
    const Repair replanned = repair_after_obstacle(from_scratch, seed);
    CHECK(repaired.repaired);
    CHECK(replanned.repaired);
    drrt_checks += repaired.collision_checks;
    scratch_checks += replanned.collision_checks;
  }
  INFO("mean checks: DRRT " << drrt_checks / seeds << ", iterated RRT " << scratch_checks / seeds);
  CHECK(drrt_checks < scratch_checks);
}

TEST_CASE("DRRT reaches the goal among 30 moving obstacles", "[drrt]") {
  const replan::experiments::Scenario scenario = replan::testing::dynamic_office(60);
  for (const PlannerDescription& planner : {drrt_adv_description(), drrt_noadv_description()}) {
    int successes = 0;
    for (int run = 0; run < 10; ++run) successes += replan::experiments::simulate_run(scenario, planner, run).success;
    INFO(planner.name);
    CHECK(successes >= 7);
  }
}
