#include "planners/rrt/rrt.h"

#include <catch2/catch.hpp>

#include "experiments/sim/simulation.h"
#include "planners/rrt/single_tree_rrt.h"
#include "support/dynamic_office.h"
#include "support/fixed_problem.h"
#include "support/planner_harness.h"

using namespace replan::geometry;
using namespace replan::planners;
using namespace replan::testing;

namespace {

// A 200 x 200 room with a block in the middle, for a robot of half-size 2.
CollisionChecker room_with_block() {
  CollisionChecker checker(Box{{0, 0}, {200, 200}}, 2);
  checker.add_static(Obstacle{0, Box{{80, 60}, {120, 140}}});
  return checker;
}

}  // namespace

TEST_CASE("rrt finds certified paths on both thesis maps", "[rrt-basic]") {
  for (const std::string map : {"data/maps/office.rmap", "data/maps/800.rmap"}) {
    const auto result = replan::testing::plan_on_static_map(rrt_description(), map, 100);
    INFO(map);
    CHECK(result.uncertified == 0);
    CHECK(result.certified >= 97);
  }
}

TEST_CASE("rrt reaches a goal within a step by its first extension", "[rrt-basic]") {
  const CollisionChecker known = room_with_block();
  LookupCounter lookups;
  const auto planner = make_planner(rrt_description(), lookups, 1);
  const WorldChanges no_changes;
  const PlanningContext context{{10, 10}, {30, 20}, known, no_changes, 0};
  REQUIRE(plan_until_path(*planner, context, lookups, 1));
  CHECK(planner->path().waypoints() == std::vector<Point>{{10, 10}, {30, 20}});
  CHECK(lookups.lookups == 1);
  // The motion, then the path's check against what is known now.
  CHECK(known.collision_checks() == 2);
}

TEST_CASE("rrt grows its tree by steps of at most `step`", "[rrt-basic]") {
  const CollisionChecker known = room_with_block();
  for (const double step : {5.0, 30.0}) {
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      LookupCounter lookups;
      const auto planner = make_planner(rrt_description(), lookups, seed, {{"step", step}});
      const WorldChanges no_changes;
      const PlanningContext context{{100, 20}, {100, 180}, known, no_changes, 0};
      REQUIRE(plan_until_path(*planner, context, lookups));
      const auto& points = planner->path().waypoints();
      for (std::size_t i = 1; i < points.size(); ++i)
        CHECK(distance(points[i - 1], points[i]) <= step * (1 + 1e-12));  // the step end is rounded
      CHECK(planner->path().is_free(known));
    }
  }
}

TEST_CASE("a blocked extension adds nothing, or its midpoint under the thesis's rule", "[rrt-basic]") {
  const CollisionChecker known = room_with_block();
  for (const auto blocked : {BlockedExtension::trapped, BlockedExtension::midpoint}) {
    LookupCounter lookups;
    SingleTreeRrt search({50, 100}, {180, 100}, 30, blocked, replan::geometry::NearestNeighborsKind::brute_force,
                         lookups);
    const auto checks_before = known.collision_checks();
    // A step towards (80, 100) meets the block, inflated to x = 78.
    const auto extension = search.extend({150, 100}, known);
    REQUIRE(extension.contact);
    CHECK(extension.contact->point.x == Approx(78));
    if (blocked == BlockedExtension::trapped) {
      CHECK(search.tree().size() == 1);
      CHECK(known.collision_checks() - checks_before == 1);
    } else {
      CHECK(search.tree().size() == 2);
      CHECK(search.tree().point(1).x == Approx(64));
      CHECK(known.collision_checks() - checks_before == 2);  // the contact, then the certified midpoint motion
    }
  }
}

TEST_CASE("rrt keeps a free path and searches from scratch when it is blocked", "[rrt-basic]") {
  CollisionChecker known = room_with_block();
  LookupCounter lookups;
  const auto planner = make_planner(rrt_description(), lookups, 7);
  const WorldChanges no_changes;
  const PlanningContext context{{100, 20}, {100, 180}, known, no_changes, 0};
  REQUIRE(plan_until_path(*planner, context, lookups));
  const auto first = planner->path().waypoints();
  CHECK(planner->restarts() == 1);

  // Nothing changed: the path is checked (one check a segment) and kept, with no look-up.
  const auto lookups_before = lookups.lookups;
  const auto checks_before = known.collision_checks();
  REQUIRE(plan_until_path(*planner, context, lookups, 1));
  CHECK(planner->path().waypoints() == first);
  CHECK(lookups.lookups == lookups_before);
  CHECK(known.collision_checks() - checks_before == first.size() - 1);

  // A wall across the whole passage the path took blocks it: a new tree goes the other way.
  const bool went_left = std::any_of(first.begin(), first.end(), [](Point p) { return p.x < 80; });
  known.add_static(went_left ? Obstacle{1, Box{{0, 95}, {80, 105}}} : Obstacle{1, Box{{120, 95}, {200, 105}}});
  REQUIRE(plan_until_path(*planner, context, lookups));
  CHECK(planner->restarts() == 2);
  CHECK(planner->path().is_free(known));
}

TEST_CASE("rrt with post_process offers a shortcut path that is still free", "[rrt-basic]") {
  const CollisionChecker known = room_with_block();
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    LookupCounter raw_lookups, shortcut_lookups;
    const auto raw = make_planner(rrt_description(), raw_lookups, seed);
    const auto shortcut = make_planner(rrt_description(), shortcut_lookups, seed, {{"post_process", 1}});
    const WorldChanges no_changes;
    const PlanningContext context{{100, 20}, {100, 180}, known, no_changes, 0};
    REQUIRE(plan_until_path(*raw, context, raw_lookups));
    REQUIRE(plan_until_path(*shortcut, context, shortcut_lookups));
    // The same stream grows the same tree; only the offered path differs.
    CHECK(shortcut->path().size() < raw->path().size());
    CHECK(shortcut->path().length() <= raw->path().length());
    CHECK(shortcut->path().is_free(known));
  }
}

TEST_CASE("rrt reaches the goal among the moving obstacles of map 1", "[rrt-basic]") {
  const auto scenario = replan::testing::dynamic_office(60);
  int successes = 0;
  for (int run = 0; run < 10; ++run)
    successes += replan::experiments::simulate_run(scenario, rrt_description(), run).success;
  CHECK(successes >= 8);
}
