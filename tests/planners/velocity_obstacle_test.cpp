#include "planners/safety/velocity_obstacle_planner.h"

#include <catch2/catch.hpp>

#include "experiments/runner/conformance.h"
#include "experiments/scenario/planner_parameters.h"
#include "experiments/scenario/scenario_error.h"
#include "planners/catalogue/make_planner.h"
#include "planners/catalogue/planner_catalogue.h"
#include "planners/safety/predicted_contact.h"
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

// The encounter touches the obstacle bare and not behind the layer, which reaches the goal.
void check_layer_avoids(const std::string& name, Point obstacle_start, Point per_tick) {
  const Encounter bare = bare_and_wrapped(name, false, obstacle_start, per_tick);
  REQUIRE(bare.touched);
  const Encounter wrapped = bare_and_wrapped(name, true, obstacle_start, per_tick);
  CHECK_FALSE(wrapped.touched);
  CHECK(wrapped.reached_goal);
}

}  // namespace

TEST_CASE("the velocity-obstacle layer avoids a head-on obstacle the bare planner touches", "[vo]") {
  // Straight down the robot's line towards it at 53 % of the robot's speed: multistage
  // repairs its path around where the obstacle is, and the obstacle comes on into it.
  constexpr Point from{250, 100};
  constexpr Point per_tick{-4, 0};
  check_layer_avoids("multistage", from, per_tick);
}

TEST_CASE("the velocity-obstacle layer avoids a crossing obstacle the bare planner touches", "[vo]") {
  // Across the robot's line at x = 200 at 53 % of the robot's speed, its centre on the
  // line at tick 22.5, just after the robot's (tick 20): neither planner sees it on its
  // path until it is too late.
  constexpr Point from{200, 10};
  constexpr Point per_tick{0, 4};
  for (const std::string name : {"multistage", "rrt-connect"}) {
    INFO(name);
    check_layer_avoids(name, from, per_tick);
  }
}

TEST_CASE("the velocity-obstacle layer escapes an obstacle beside the start it has not yet seen move", "[vo]") {
  // One unit from the robot's square at the start, coming straight at it across its line
  // at 53 % of the robot's speed: over the first tick the robot has one sighting, so no velocity, and a
  // layer that takes the obstacle as standing lets the planner's step along the line run
  // into it (a quarter of the tick in, the robot then 1.9 along). What it may reach in the
  // tick, at the environment's top speed, leaves the robot a step away from it.
  constexpr Point from{50, 111};
  constexpr Point per_tick{0, -4};
  check_layer_avoids("multistage", from, per_tick);
}

TEST_CASE("what an obstacle may reach in a tick grows at its speed from where it was sensed", "[vo]") {
  // Config-space box [0, 10] x [0, 10] (the obstacle's footprint inflated by the robot's
  // half-size), sensed moving at 4 a tick; the robot is a point.
  SensedObstacle obstacle{obstacle_id, {{0, 0}, {10, 10}}, {4, 0}, 4};
  const std::vector<SensedObstacle> obstacles{obstacle};
  // Standing 2 to the right of it: reached when 4 t = 2, at half the tick.
  const TimedPolyline standing{{{12, 5}}, {0}};
  CHECK(earliest_reachable_contact(standing, obstacles, 0, 0).value_or(-1) == Approx(0.5));
  // With a margin of 1 the region grows at 5 a tick: reached at 2 / 5.
  CHECK(earliest_reachable_contact(standing, obstacles, 0, 1).value_or(-1) == Approx(0.4));
  // Driving away at 7.5 a tick, faster than the region grows: never reached.
  const TimedPolyline fleeing{{{12, 5}, {19.5, 5}}, {0, 1}};
  CHECK_FALSE(earliest_reachable_contact(fleeing, obstacles, 0, 0));
  // Driving across its corner: from (16, 16) to (16, -4) over the tick, x gap 6 closing at
  // 4 (reached from t = 1.5, past the tick): clear; from (13, 16) the x gap 3 closes at
  // t = 0.75, and y = 16 - 20 t lies within [-4 t, 10 + 4 t] from t = 0.25 on: at 0.75.
  CHECK_FALSE(earliest_reachable_contact({{{16, 16}, {16, -4}}, {0, 1}}, obstacles, 0, 0));
  CHECK(earliest_reachable_contact({{{13, 16}, {13, -4}}, {0, 1}}, obstacles, 0, 0).value_or(-1) == Approx(0.75));
  // Not yet seen moving: it grows at the unseen speed given, 8 here, so 2 / 8.
  obstacle.speed_per_tick.reset();
  CHECK(earliest_reachable_contact(standing, {obstacle}, 8, 0).value_or(-1) == Approx(0.25));
}

TEST_CASE("NAME+vo is found for any planner, with the layer's parameters after NAME's", "[vo]") {
  const PlannerDescription& bare = planner_named("drrt-noadv");
  const PlannerDescription& wrapped = planner_named("drrt-noadv+vo");
  CHECK(wrapped.name == "drrt-noadv+vo");
  REQUIRE(wrapped.parameters.size() == bare.parameters.size() + 5);
  for (std::size_t i = 0; i < bare.parameters.size(); ++i) CHECK(wrapped.parameters[i].name == bare.parameters[i].name);
  CHECK(wrapped.parameters.back().name == "vo_unseen_speed");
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
  CHECK(values.at("vo_horizon_ticks") == 10);
  scenario.planner_parameters["multistage+vo"] = {{"vo_margni", {2.5, 7}}};
  CHECK_THROWS_WITH(replan::experiments::resolve_planner_parameters(scenario, wrapped),
                    Catch::Contains("s.toml:7") && Catch::Contains("did you mean 'vo_margin'?"));
}
