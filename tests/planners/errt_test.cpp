#include "planners/rrt/errt.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "experiments/sim/simulation.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "support/dynamic_office.h"
#include "support/fixed_problem.h"
#include "support/planner_harness.h"

using namespace replan::geometry;
using namespace replan::planners;
using namespace replan::testing;

namespace {

replan::geometry::Map office() {
  return replan::geometry::read_map(std::filesystem::path(REPLAN_SOURCE_DIR) / "data/maps/office.rmap");
}

CollisionChecker known_office(const replan::geometry::Map& map) {
  return replan::geometry::make_collision_checker(map, replan::geometry::HiddenObstacles::included);
}

}  // namespace

TEST_CASE("errt finds certified paths on both thesis maps", "[errt-planner]") {
  for (const std::string map : {"data/maps/office.rmap", "data/maps/800.rmap"}) {
    const auto result = replan::testing::plan_on_static_map(errt_description(), map, 100);
    INFO(map);
    CHECK(result.uncertified == 0);
    CHECK(result.certified >= 97);
  }
}

TEST_CASE("after a first plan the waypoint cache holds its waypoints", "[errt-planner]") {
  const auto map = office();
  for (const double capacity : {10000.0, 50.0, 5.0}) {
    const CollisionChecker known = known_office(map);
    LookupCounter lookups;
    const auto planner = make_planner(errt_description(), lookups, 3, {{"cache_capacity", capacity}});
    const WorldChanges no_changes;
    const PlanningContext context{*map.start, *map.goal, known, no_changes, 0};
    REQUIRE(plan_until_path(*planner, context, lookups));
    const auto& plan = planner->path().waypoints();
    const auto& cached = dynamic_cast<const Errt&>(*planner).waypoint_cache().waypoints();
    INFO("capacity " << capacity << ", plan of " << plan.size());
    if (capacity >= static_cast<double>(plan.size())) {
      CHECK(cached == plan);
    } else {
      CHECK(cached.size() == static_cast<std::size_t>(capacity));
      for (const Point waypoint : cached) CHECK(std::find(plan.begin(), plan.end(), waypoint) != plan.end());
    }
  }
}

TEST_CASE("errt replans around a small new obstacle with fewer checks thanks to its cache", "[errt-planner]") {
  const auto map = office();
  const int seeds = 30;
  double with_cache = 0, without_cache = 0;
  for (std::uint64_t seed = 0; seed < seeds; ++seed) {
    for (const double waypoint_probability : {0.6, 0.0}) {
      CollisionChecker known = known_office(map);
      LookupCounter lookups;
      const auto planner =
          make_planner(errt_description(), lookups, seed, {{"waypoint_probability", waypoint_probability}});
      const WorldChanges no_changes;
      const PlanningContext context{*map.start, *map.goal, known, no_changes, 0};
      REQUIRE(plan_until_path(*planner, context, lookups));
      // An obstacle of 2 x 2 (12 x 12 for the robot) on the plan's middle waypoint.
      const auto& plan = planner->path().waypoints();
      const Point middle = plan[plan.size() / 2];
      known.add_static(Obstacle{1000, Box{{middle.x - 1, middle.y - 1}, {middle.x + 1, middle.y + 1}}});
      REQUIRE_FALSE(planner->path().is_free(known));
      const auto checks_before = known.collision_checks();
      REQUIRE(plan_until_path(*planner, context, lookups));
      CHECK(planner->path().is_free(known));
      const double checks = static_cast<double>(known.collision_checks() - checks_before) / seeds;
      (waypoint_probability > 0 ? with_cache : without_cache) += checks;
    }
  }
  INFO("mean collision checks to replan: with the cache " << with_cache << ", without " << without_cache);
  CHECK(with_cache < without_cache);
}

TEST_CASE("errt reaches the goal among the moving obstacles of map 1", "[errt-planner]") {
  const auto scenario = replan::testing::dynamic_office(60);
  int successes = 0;
  for (int run = 0; run < 10; ++run)
    successes += replan::experiments::simulate_run(scenario, errt_description(), run).success;
  CHECK(successes >= 8);
}
