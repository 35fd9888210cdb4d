#include "planners/rtrrtstar/rt_rrt_star.h"

#include <algorithm>
#include <catch2/catch.hpp>

#include "experiments/sim/simulation.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "planners/core/budget.h"
#include "support/dynamic_office.h"
#include "support/fixed_problem.h"
#include "support/test_files.h"

using namespace replan::geometry;
using namespace replan::planners;
using replan::test_support::source;

TEST_CASE("RT-RRT* never spends more than its budget in a tick", "[rt-rrt-star]") {
  constexpr double budget = 2000;
  SECTION("among 30 moving obstacles, driving") {
    replan::experiments::Scenario scenario = replan::testing::dynamic_office(10);
    scenario.work_per_tick = budget;
    for (int run = 0; run < 3; ++run) {
      std::vector<double> work;
      replan::experiments::RunOutputs outputs;
      outputs.tick_work = &work;
      replan::experiments::simulate_run(scenario, rt_rrt_star_description(), run, outputs);
      INFO("run " << run);
      REQUIRE(work.size() > 100);
      CHECK(*std::max_element(work.begin(), work.end()) <= budget);
    }
  }
  SECTION("with small budgets, held at the start") {
    const Map map = read_map(source("data/maps/office.rmap"));
    const CollisionChecker known = make_collision_checker(map, HiddenObstacles::included);
    for (const double small : {1.0, 2.0, 3.0, 7.0, 50.0}) {
      LookupCounter lookups;
      const auto planner = replan::testing::make_planner(rt_rrt_star_description(), lookups, 1);
      const WorldChanges none;
      double worst = 0;
      for (int tick = 0; tick < 200; ++tick) {
        const Budget tick_budget = Budget::of_work(small, known, lookups);
        planner->plan({*map.start, *map.goal, known, none, 0}, tick_budget);
        worst = std::max(worst, tick_budget.spent());
      }
      INFO("budget " << small);
      CHECK(worst <= small);
    }
  }
}

TEST_CASE("RT-RRT*'s path cost to a fixed goal on a static map never rises", "[rt-rrt-star]") {
  const Map map = read_map(source("data/maps/office.rmap"));
  const CollisionChecker known = make_collision_checker(map, HiddenObstacles::included);
  int improved = 0;
  for (int seed = 0; seed < 5; ++seed) {
    INFO("seed " << seed);
    LookupCounter lookups;
    const auto planner = replan::testing::make_planner(rt_rrt_star_description(), lookups, seed);
    const WorldChanges none;
    double first = -1;
    double last = -1;
    for (int tick = 0; tick < 300; ++tick) {
      planner->plan({*map.start, *map.goal, known, none, 0}, Budget::of_work(2000, known, lookups));
      const Path& path = planner->path();
      if (path.back() != *map.goal) {
        // Once the goal is reached, the path leads to it every tick after.
        CHECK(first < 0);
        continue;
      }
      CHECK(path.front() == *map.start);
      const double cost = path.length();
      if (first < 0) first = cost;
      INFO("tick " << tick);
      CHECK((last < 0 || cost <= last));
      last = cost;
    }
    REQUIRE(first > 0);
    improved += last < first;
  }
  // The rewiring does shorten paths, so the check above is not vacuous.
  CHECK(improved >= 4);
}
