#include "planners/safety/velocity_obstacle_planner.h"

#include <catch2/catch.hpp>

#include "experiments/runner/conformance.h"
#include "experiments/scenario/planner_parameters.h"
#include "experiments/scenario/scenario_error.h"
#include "planners/catalogue/make_planner.h"
#include "planners/catalogue/planner_catalogue.h"
#include "support/swept_oracle.h"
#include "support/test_files.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;

namespace {

// An open 400 x 200 world, robot and obstacle both of half-size 5, the robot at 150 per
// second in ticks of 50 ms (a 7.5 step) from (50, 100) to (350, 100), one obstacle on a
// straight course at a constant velocity the robot never reads.
constexpr Box world_bounds{{0, 0}, {400, 200}};
constexpr double half_size = 5;
constexpr double step = 7.5;
constexpr Point start{50, 100};
constexpr Point goal{350, 100};
constexpr ObstacleId obstacle_id = 0;

Box square(Point centre) {
  return {{centre.x - half_size, centre.y - half_size}, {centre.x + half_size, centre.y + half_size}};
}

struct Encounter {
  bool reached_goal = false;
  bool touched = false;
};

// The closed loop, as the simulation runs it: plan, drive the step (the polyline at the
// step's speed, then standing), the obstacle moving meanwhile; contact is decided by the
// exact rational oracle of the swept test, apart from the code under test.
Encounter encounter(Planner& planner, Point obstacle_start, Point per_tick, int ticks = 200) {
  CollisionChecker known(world_bounds, half_size);
  LookupCounter lookups;
  Point robot = start;
  Encounter result;
  for (int tick = 0; tick < ticks && robot != goal; ++tick) {
    const Point obstacle{obstacle_start.x + tick * per_tick.x, obstacle_start.y + tick * per_tick.y};
    known.set_moving(obstacle_id, square(obstacle));
    const WorldChanges changes;
    planner.plan(PlanningContext{robot, goal, known, changes, tick * 0.05}, Budget::of_work(2000, known, lookups));
    std::vector<Point> driven{robot};
    if (planner.may_advance()) driven = planner.advance_robot(step);
    double time = 0;
    for (std::size_t i = 0; i < driven.size(); ++i) {
      const bool last = i + 1 == driven.size();
      const Point to = last ? driven[i] : driven[i + 1];
      const double end = last ? 1 : std::min(1.0, time + distance(driven[i], to) / step);
      const replan::testing::SweptCase piece{{driven[i], to}, half_size, {square(obstacle), per_tick}, {time, end}};
      if (replan::testing::SweptOracle(piece).contact_times()) result.touched = true;
      time = end;
    }
    robot = driven.back();
  }
  result.reached_goal = robot == goal;
  return result;
}

Encounter bare_and_wrapped(const std::string& name, bool wrapped, Point obstacle_start, Point per_tick) {
  LookupCounter lookups;
  const auto planner = make_planner(wrapped ? name + "+vo" : name, Random(7), lookups);
  return encounter(*planner, obstacle_start, per_tick);
}

}  // namespace

TEST_CASE("the velocity-obstacle layer avoids a head-on obstacle the bare planner touches", "[vo]") {
  // Straight down the robot's line towards it at 53 % of the robot's speed: multistage
  // repairs its path around where the obstacle is, and the obstacle comes on into it.
  constexpr Point from{250, 100};
  constexpr Point per_tick{-4, 0};
  const Encounter bare = bare_and_wrapped("multistage", false, from, per_tick);
  REQUIRE(bare.touched);
  const Encounter wrapped = bare_and_wrapped("multistage", true, from, per_tick);
  CHECK_FALSE(wrapped.touched);
  CHECK(wrapped.reached_goal);
}

TEST_CASE("the velocity-obstacle layer avoids a crossing obstacle the bare planner touches", "[vo]") {
  // Across the robot's line at x = 200 at 53 % of the robot's speed, its centre on the
  // line at tick 22.5, just after the robot's (tick 20): neither planner sees it on its
  // path until it is too late.
  constexpr Point from{200, 10};
  constexpr Point per_tick{0, 4};
  for (const std::string name : {"multistage", "rrt-connect"}) {
    INFO(name);
    const Encounter bare = bare_and_wrapped(name, false, from, per_tick);
    REQUIRE(bare.touched);
    const Encounter wrapped = bare_and_wrapped(name, true, from, per_tick);
    CHECK_FALSE(wrapped.touched);
    CHECK(wrapped.reached_goal);
  }
}

TEST_CASE("NAME+vo is found for any planner, with the layer's parameters after NAME's", "[vo]") {
  const PlannerDescription& bare = planner_named("drrt-noadv");
  const PlannerDescription& wrapped = planner_named("drrt-noadv+vo");
  CHECK(wrapped.name == "drrt-noadv+vo");
  REQUIRE(wrapped.parameters.size() == bare.parameters.size() + 4);
  for (std::size_t i = 0; i < bare.parameters.size(); ++i) CHECK(wrapped.parameters[i].name == bare.parameters[i].name);
  CHECK(wrapped.parameters.back().name == "vo_margin");
  CHECK(&planner_named("drrt-noadv+vo") == &wrapped);
  CHECK(find_planner("no-such-planner+vo") == nullptr);
  LookupCounter lookups;
  CHECK_THROWS_WITH(make_planner("multistage+vo", Random(1), lookups, {{"vo_horizon_ticks", 0}}),
                    Catch::Contains("vo_horizon_ticks"));
}

TEST_CASE("wrapped planners pass every conformance check", "[vo][conformance]") {
  for (const std::string name : {"multistage+vo", "drrt-noadv+vo", "mprrt-adv+vo"}) {
    const auto result =
        replan::experiments::check_conformance(planner_named(name), replan::test_support::source("data/scenarios"));
    for (const auto& check : result.checks) {
      INFO(name << " " << check.name << ": " << check.detail);
      CHECK(check.passed);
    }
  }
}

TEST_CASE("a scenario sets a wrapped planner's parameters and the layer's under NAME+vo", "[vo][parameters]") {
  replan::experiments::Scenario scenario;
  scenario.source = "s.toml";
  scenario.planner_parameters["multistage+vo"] = {{"vicinity", {std::int64_t{3}, 5}}, {"vo_margin", {2.5, 6}}};
  replan::experiments::check_planner_names(scenario);
  const PlannerDescription& wrapped = planner_named("multistage+vo");
  const ParameterValues values = replan::experiments::resolve_planner_parameters(scenario, wrapped);
  CHECK(values.at("vicinity") == 3);
  CHECK(values.at("vo_margin") == 2.5);
  CHECK(values.at("vo_horizon_ticks") == 20);
  scenario.planner_parameters["multistage+vo"] = {{"vo_margni", {2.5, 7}}};
  CHECK_THROWS_WITH(replan::experiments::resolve_planner_parameters(scenario, wrapped),
                    Catch::Contains("s.toml:7") && Catch::Contains("did you mean 'vo_margin'?"));
}
