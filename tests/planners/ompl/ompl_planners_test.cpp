// OMPL's planners inside replan: every one offered finds paths our exact oracle certifies,
// with its look-ups counted where OMPL lets us, its parameters set by name, and in the
// closed loop among moving obstacles.
#include "planners/ompl/ompl_planners.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "experiments/sim/simulation.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "support/dynamic_office.h"
#include "support/fixed_problem.h"
#include "support/planner_harness.h"

using namespace replan::planners;

namespace {

const std::string office = "data/maps/office.rmap";

const replan::planners::ParameterDeclaration* declaration(const PlannerDescription& planner, const std::string& name) {
  for (const auto& candidate : planner.parameters) {
    if (candidate.name == name) return &candidate;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("ompl: names reach OMPL's planners; unknown ones are refused with the list", "[ompl]") {
  CHECK(find_planner("ompl:RRTConnect") == &ompl_planner("ompl:RRTConnect"));
  CHECK(find_planner("ompl:RRTConnect")->name == "ompl:RRTConnect");
  CHECK_THROWS_WITH(find_planner("ompl:RRTMagic"),
                    Catch::Contains("no OMPL planner named 'ompl:RRTMagic'") && Catch::Contains("ompl:KPIECE1"));
  const auto names = replan::planners::ompl_planner_names();
  for (const std::string required : {"ompl:RRTConnect", "ompl:RRT", "ompl:RRTstar", "ompl:PRM", "ompl:KPIECE1",
                                     "ompl:BiTRRT", "ompl:LazyPRM", "ompl:EST", "ompl:SBL", "ompl:InformedRRTstar"}) {
    CHECK(std::find(names.begin(), names.end(), required) != names.end());
  }
}

TEST_CASE("OMPL's parameters are declared by name, with motion_validation beside them", "[ompl]") {
  const PlannerDescription& rrt = ompl_planner("ompl:RRT");
  const auto* goal_bias = declaration(rrt, "goal_bias");
  REQUIRE(goal_bias);
  CHECK(goal_bias->default_value == Approx(0.05));  // OMPL's documented default
  CHECK(goal_bias->min == 0);
  CHECK(goal_bias->max == 1);
  CHECK_FALSE(goal_bias->integer);
  const auto* validation = declaration(rrt, "motion_validation");
  REQUIRE(validation);
  CHECK(validation->choices == std::vector<std::string>{"certified", "ompl-default"});
  const auto* neighbours = declaration(ompl_planner("ompl:PRM"), "max_nearest_neighbors");
  REQUIRE(neighbours);
  CHECK(neighbours->integer);
  CHECK(neighbours->min == 8);  // OMPL suggests 8 to 1000 neighbours for PRM
  CHECK(neighbours->max == 1000);
}

TEST_CASE("every OMPL planner offered finds certified paths around three blocks", "[ompl]") {
  for (const std::string& name : replan::planners::ompl_planner_names()) {
    const auto result = replan::testing::plan_on_static_map(*find_planner(name), "tests/data/maps/small.rmap", 1, 20);
    INFO(name);
    CHECK(result.uncertified == 0);
    CHECK(result.certified == 1);
  }
}

TEST_CASE("the fast planners the comparison names find certified paths on map 1", "[ompl]") {
  for (const std::string name : {"ompl:RRTConnect", "ompl:RRT", "ompl:PRM", "ompl:KPIECE1", "ompl:BiTRRT",
                                 "ompl:LazyPRM", "ompl:EST", "ompl:SBL"}) {
    const auto result = replan::testing::plan_on_static_map(*find_planner(name), office, 3);
    INFO(name);
    CHECK(result.uncertified == 0);
    CHECK(result.certified == 3);
  }
}

TEST_CASE("look-ups go through the counting index where OMPL takes one", "[ompl]") {
  const replan::geometry::Map map = replan::geometry::read_map(std::string(REPLAN_SOURCE_DIR) + "/" + office);
  const auto known = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  const replan::planners::WorldChanges none;
  const replan::planners::PlanningContext context{*map.start, *map.goal, known, none, 0};
  for (const std::string name : {"ompl:RRTConnect", "ompl:RRTstar", "ompl:PRM"}) {
    replan::geometry::LookupCounter lookups;
    const auto planner = replan::testing::make_planner(*find_planner(name), lookups, 1);
    REQUIRE(replan::testing::plan_until_path(*planner, context, lookups, 200));
    INFO(name);
    // A tree or roadmap of more than one node was searched for its nearest nodes.
    CHECK(lookups.lookups > 1);
    CHECK(known.collision_checks() > 0);
  }
  CHECK_THAT(find_planner("ompl:KPIECE1")->summary, Catch::Contains("not counted"));
}

TEST_CASE("a parameter set by name reaches OMPL: RRT-Connect's range bounds every step", "[ompl]") {
  const replan::geometry::Map map = replan::geometry::read_map(std::string(REPLAN_SOURCE_DIR) + "/" + office);
  const auto known = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  const replan::planners::WorldChanges none;
  const replan::planners::PlanningContext context{*map.start, *map.goal, known, none, 0};
  const auto longest_step = [&](const ParameterValues& overrides) {
    replan::geometry::LookupCounter lookups;
    const auto planner = replan::testing::make_planner(*find_planner("ompl:RRTConnect"), lookups, 3, overrides);
    REQUIRE(replan::testing::plan_until_path(*planner, context, lookups, 500));
    double longest = 0;
    const auto& waypoints = planner->path().waypoints();
    for (std::size_t i = 1; i < waypoints.size(); ++i) {
      longest = std::max(longest, std::hypot(waypoints[i].x - waypoints[i - 1].x, waypoints[i].y - waypoints[i - 1].y));
    }
    return longest;
  };
  // OMPL's default range is a fifth of the space's extent, about 197 here.
  CHECK(longest_step({}) > 25);
  CHECK(longest_step({{"range", 25}}) <= 25 + 1e-9);
}

TEST_CASE("in the dynamic setting OMPL's RRT-Connect replans from scratch and mostly arrives", "[ompl]") {
  const auto scenario = replan::testing::dynamic_office(60);
  int successes = 0;
  std::uint64_t restarts = 0;
  for (int run = 0; run < 5; ++run) {
    const auto record = replan::experiments::simulate_run(scenario, *find_planner("ompl:RRTConnect"), run);
    successes += record.success;
    restarts += record.restarts;
    CHECK(record.lookups > 0);
  }
  CHECK(successes >= 4);
  CHECK(restarts > 5);  // moving obstacles block paths, and each block is a new search
}
