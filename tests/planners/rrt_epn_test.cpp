#include "planners/multistage/rrt_epn.h"

#include <catch2/catch.hpp>

#include "experiments/sim/simulation.h"
#include "support/dynamic_office.h"
#include "support/fixed_problem.h"
#include "support/planner_harness.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;

TEST_CASE("RRT-EP/N finds certified paths on both thesis maps", "[rrt-epn]") {
  const auto planner = rrt_epn_description();
  for (const std::string map : {"data/maps/office.rmap", "data/maps/800.rmap"}) {
    const auto result = replan::testing::plan_on_static_map(planner, map, 100);
    INFO(map);
    CHECK(result.uncertified == 0);
    CHECK(result.certified >= 97);
  }
}

// A corridor that a moving obstacle closes for good: RRT-Connect, which ignores moving
// obstacles, finds the straight path at once, and no individual is ever feasible.
TEST_CASE("a new RRT-Connect individual joins after stuck_seconds without a feasible one, not before", "[rrt-epn]") {
  CollisionChecker known(Box{{0, 0}, {100, 40}}, 1);
  known.set_moving(1000, Box{{50, 0}, {55, 40}});
  replan::geometry::LookupCounter lookups;
  const auto planner = replan::planners::make_planner(rrt_epn_description(), Random(21), lookups);
  const WorldChanges no_changes;
  for (int tick = 0; tick <= 100; ++tick) {
    const double now = tick / 20.0;
    planner->plan(PlanningContext{{5, 20}, {95, 20}, known, no_changes, now}, Budget::of_work(2000, known, lookups));
    INFO("at " << now << " s");
    CHECK(planner->path().size() == 1);  // nothing feasible to follow
    // The first search, then one more every two seconds.
    CHECK(planner->restarts() == 1 + static_cast<std::uint64_t>(tick / 40));
  }
}

TEST_CASE("RRT-EP/N reaches the goal among the thesis's moving obstacles in most runs", "[rrt-epn]") {
  const auto scenario = replan::testing::dynamic_office(60);
  int successes = 0;
  for (int run = 0; run < 10; ++run) {
    successes += replan::experiments::simulate_run(scenario, rrt_epn_description(), run).success;
  }
  CHECK(successes >= 8);
}
