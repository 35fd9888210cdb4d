#include "planners/multistage/multistage.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "experiments/sim/simulation.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "planners/core/post_process.h"
#include "support/dynamic_office.h"
#include "support/fixed_problem.h"
#include "support/planner_harness.h"
#include "support/test_files.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;

using replan::test_support::source;

namespace {

std::unique_ptr<Planner> make_multistage(LookupCounter& lookups, const ParameterValues& overrides = {}) {
  return replan::planners::make_planner(multistage_description(), Random(3), lookups, overrides);
}

// A 200 x 60 world split by two walls into a left and a right part joined by one corridor
// at y in (24, 36), free for a robot of half-size 2 at y in (26, 34) only. A moving
// obstacle parked across it leaves no way through: arc and mut cannot succeed.
constexpr Point corridor_start{10, 30};
constexpr Point corridor_goal{190, 30};
constexpr Box parked_footprint{{95, 25}, {105, 35}};

CollisionChecker blocked_corridor() {
  CollisionChecker known(Box{{0, 0}, {200, 60}}, 2);
  known.add_static(Obstacle{0, Box{{60, 0}, {140, 24}}});
  known.add_static(Obstacle{1, Box{{60, 36}, {140, 60}}});
  known.set_moving(100, parked_footprint);
  return known;
}

// Calls plan() once at simulated time `now`, as the run loop would with a fresh budget.
void plan_at(Planner& planner, const CollisionChecker& known, LookupCounter& lookups, double now,
             Point robot = corridor_start) {
  const WorldChanges changes;
  planner.plan(PlanningContext{robot, corridor_goal, known, changes, now}, Budget::of_work(2000, known, lookups));
}

}  // namespace

TEST_CASE("multistage finds certified paths on both thesis maps", "[multistage]") {
  const auto planner = multistage_description();
  for (const std::string map : {"data/maps/office.rmap", "data/maps/800.rmap"}) {
    const auto result = replan::testing::plan_on_static_map(planner, map, 100);
    INFO(map);
    CHECK(result.uncertified == 0);
    CHECK(result.certified >= 97);
  }
}

TEST_CASE("multistage restarts after restart_seconds on the same obstacle, not before", "[multistage]") {
  const CollisionChecker known = blocked_corridor();
  LookupCounter lookups;
  const auto planner = make_multistage(lookups);
  // The first stage ignores the parked obstacle: its straight path is found at once, and
  // the repair spends the rest of every tick in vain. The path is blocked from the robot
  // on, so the robot is offered nothing to drive.
  for (const double now : {0.0, 0.25, 0.5, 0.75, 0.999}) {
    plan_at(*planner, known, lookups, now);
    INFO("now " << now);
    CHECK(planner->restarts() == 1);
    CHECK(planner->path().waypoints() == std::vector<Point>{corridor_start});
    CHECK_FALSE(planner->may_advance());
  }
  plan_at(*planner, known, lookups, 1.0);
  CHECK(planner->restarts() == 2);
  // The new path meets the same obstacle: its clock starts at the restart.
  plan_at(*planner, known, lookups, 1.999);
  CHECK(planner->restarts() == 2);
  plan_at(*planner, known, lookups, 2.0);
  CHECK(planner->restarts() == 3);
}

TEST_CASE("multistage's restart clock follows the obstacle met first and the parameter", "[multistage]") {
  CollisionChecker known = blocked_corridor();
  LookupCounter lookups;
  const auto planner = make_multistage(lookups, {{"restart_seconds", 0.5}});
  plan_at(*planner, known, lookups, 0.0);
  plan_at(*planner, known, lookups, 0.25);
  CHECK(planner->restarts() == 1);
  // Another obstacle takes the parked one's place: the clock starts again.
  known.remove_moving(100);
  known.set_moving(101, parked_footprint);
  plan_at(*planner, known, lookups, 0.5);
  plan_at(*planner, known, lookups, 0.75);
  CHECK(planner->restarts() == 1);
  plan_at(*planner, known, lookups, 1.0);
  CHECK(planner->restarts() == 2);
}

TEST_CASE("multistage lets the robot drive the free beginning of a path it repairs", "[multistage]") {
  CollisionChecker known = blocked_corridor();
  LookupCounter lookups;
  const auto planner = make_multistage(lookups);
  // From low in the left part no segment runs along the corridor as far as the parked
  // obstacle, so the path's first segment is free and a later one is blocked.
  const Point low_left{10, 55};
  for (int tick = 0; tick < 20 && !planner->may_advance(); ++tick) plan_at(*planner, known, lookups, 0, low_left);
  REQUIRE(planner->may_advance());
  CHECK(planner->path().front() == low_left);
  CHECK(planner->path().back() != corridor_goal);
  CHECK(planner->path().is_free(known));
  planner->advance_robot(7.5);
  const Point driven_to = planner->path().front();
  CHECK(driven_to != low_left);
  // The obstacle leaves: the whole path is offered, from where the robot is.
  known.remove_moving(100);
  plan_at(*planner, known, lookups, 0.05, driven_to);
  CHECK(planner->path().front() == driven_to);
  CHECK(planner->path().back() == corridor_goal);
  CHECK(planner->path().is_free(known));
  CHECK(planner->restarts() == 1);
}

TEST_CASE("multistage does no busy work on a free, post-processed path", "[multistage]") {
  const auto map = replan::geometry::read_map(source("data/maps/office.rmap"));
  CollisionChecker known = replan::geometry::make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  LookupCounter lookups;
  const auto planner = make_multistage(lookups);
  const WorldChanges nothing;
  const auto plan_with = [&](const WorldChanges& changes) {
    planner->plan(
        PlanningContext{planner->path().empty() ? *map.start : planner->path().front(), *map.goal, known, changes, 0},
        Budget::of_work(2000, known, lookups));
  };
  for (int tick = 0; tick < 20 && !planner->may_advance(); ++tick) plan_with(nothing);
  REQUIRE(planner->may_advance());
  REQUIRE(planner->path().back() == *map.goal);

  // Nothing changed: only the path's validity check, one check per segment.
  auto offered = planner->path().waypoints();
  auto checks = known.collision_checks();
  auto looked_up = lookups.lookups;
  plan_with(nothing);
  CHECK(known.collision_checks() - checks == offered.size() - 1);
  CHECK(lookups.lookups == looked_up);
  CHECK(planner->path().waypoints() == offered);

  // The robot drove on: the same, on what is left of the path.
  planner->advance_robot(7.5);
  offered = planner->path().waypoints();
  checks = known.collision_checks();
  plan_with(nothing);
  CHECK(known.collision_checks() - checks == offered.size() - 1);
  CHECK(planner->path().waypoints() == offered);

  // An obstacle moved (far from the path): postProcess runs again, as the thesis's does every
  // call, after the validity check and on top of nothing else.
  const Box far_away{{770, 560}, {780, 570}};
  known.set_moving(50, far_away);
  WorldChanges moved;
  moved.moved.push_back({50, far_away, far_away});
  checks = known.collision_checks();
  const auto shortened = replan::planners::post_process(planner->path(), known).waypoints();
  const auto post_process_checks = known.collision_checks() - checks;
  checks = known.collision_checks();
  plan_with(moved);
  CHECK(known.collision_checks() - checks == (offered.size() - 1) + post_process_checks);
  CHECK(lookups.lookups == looked_up);
  CHECK(planner->path().waypoints() == shortened);
}

TEST_CASE("multistage reaches the goal among map 1's moving obstacles", "[multistage]") {
  const replan::experiments::Scenario scenario = replan::testing::dynamic_office(60);
  int successes = 0;
  for (int run = 0; run < 10; ++run) {
    const auto record = replan::experiments::simulate_run(scenario, multistage_description(), run);
    successes += record.success;
  }
  CHECK(successes >= 8);
}
