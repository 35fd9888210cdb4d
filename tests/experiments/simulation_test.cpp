#include "experiments/sim/simulation.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "planners/catalogue/planner_catalogue.h"
#include "planners/rrt/rrt_connect.h"
#include "support/test_files.h"

using namespace replan::experiments;
using namespace replan::geometry;
using namespace replan::planners;

using replan::test_support::source;

namespace {

Scenario scenario_on(const std::string& map, Environment environment) {
  Scenario scenario;
  scenario.name = std::filesystem::path(map).stem().string();
  scenario.source = source("tests/data/worlds/in-code.toml");
  scenario.map = source(map);
  scenario.environment = environment;
  return scenario;
}

Scenario dynamic_map1() {
  Scenario scenario = scenario_on("data/maps/office.rmap", Environment::dynamic);
  scenario.moving.count = 30;
  scenario.moving.positions = source("data/maps/office-dynamic.moving.txt");
  scenario.cutoff_seconds = 20;
  return scenario;
}

const PlannerDescription& baseline() { return *replan::planners::find_planner("rrt-connect"); }

std::string trace_of(const Scenario& scenario, int run, RunRecord& record) {
  std::ostringstream trace;
  RunOutputs outputs;
  outputs.trace = &trace;
  record = simulate_run(scenario, baseline(), run, outputs);
  return trace.str();
}

bool same_record(const RunRecord& a, const RunRecord& b) {
  return a.success == b.success && a.time_to_goal == b.time_to_goal && a.collision_checks == b.collision_checks &&
         a.lookups == b.lookups && a.path_length == b.path_length && a.stalled_seconds == b.stalled_seconds &&
         a.restarts == b.restarts && a.contacts == b.contacts && a.first_contact_time == b.first_contact_time &&
         a.min_clearance == b.min_clearance && a.ticks == b.ticks;
}

// Drives straight at y = 30 from start to goal and, every tick, asks the known world
// whether the hidden block's centre is free: the only way a planner can learn of it.
class HiddenBlockProbe final : public Planner {
 public:
  struct Observation {
    double robot_x;
    bool block_known;
    std::size_t appeared;
  };
  explicit HiddenBlockProbe(std::vector<Observation>& observations) : observations_(observations) {}
  void plan(const PlanningContext& context, const Budget&) override {
    observations_.push_back(
        {context.robot.x, !context.known.is_free(Point{52.5, 10}), context.changes.appeared.size()});
    path_ = Path({context.robot, context.goal});
  }
  bool may_advance() const override { return true; }
  void append_tree_edges(std::vector<replan::geometry::Segment>&) const override {}

 private:
  std::vector<Observation>& observations_;
};

}  // namespace

TEST_CASE("a run repeated with its seed is identical; another seed differs", "[simulation]") {
  const Scenario scenario = dynamic_map1();
  RunRecord first, again, other;
  const std::string first_trace = trace_of(scenario, 3, first);
  const std::string again_trace = trace_of(scenario, 3, again);
  const std::string other_trace = trace_of(scenario, 4, other);
  CHECK(same_record(first, again));
  CHECK(first_trace == again_trace);
  CHECK(first_trace != other_trace);
  CHECK_FALSE(same_record(first, other));
  // A comment line with the units and sizes, then the header naming every moving obstacle
  // (ids after the map's 36 walls); each tick is one row, each tick the robot moves in at least
  // one turn point.
  CHECK(first_trace.rfind("# tick: ", 0) == 0);
  const std::string second_line = first_trace.substr(first_trace.find('\n') + 1);
  CHECK(second_line.rfind("tick,time,robot_x,robot_y,moved,obs36_x,obs36_y,obs37_x", 0) == 0);
  CHECK(first_trace.find("half-size 5; moved") != std::string::npos);
  CHECK(first_trace.find("moving ones start at 36.") != std::string::npos);
  // Turn points within a tick are comment lines of their own, before the tick's row.
  std::istringstream lines(first_trace);
  std::uint64_t rows = 0, pieces = 0;
  for (std::string line; std::getline(lines, line);) (line.rfind("# piece,", 0) == 0 ? pieces : rows) += 1;
  CHECK(rows == first.ticks + 3);
  CHECK(pieces >= first.ticks - static_cast<std::uint64_t>(first.stalled_seconds / scenario.tick_seconds + 0.5));
}

TEST_CASE("an unreachable goal ends at the cutoff without success", "[simulation]") {
  Scenario scenario = scenario_on("tests/data/worlds/walled_goal.rmap", Environment::static_map);
  scenario.cutoff_seconds = 3;
  const RunRecord record = simulate_run(scenario, baseline(), 0);
  CHECK_FALSE(record.success);
  CHECK_FALSE(record.time_to_goal);
  CHECK(record.ticks == 60);
  CHECK(record.contacts == 0);
  CHECK(record.stalled_seconds == Approx(3));
}

TEST_CASE("a start inside an obstacle is refused with the file named", "[simulation]") {
  Scenario scenario = scenario_on("tests/data/worlds/near_wall.rmap", Environment::static_map);
  scenario.robot_half_size = 2.5;
  CHECK_THROWS_WITH(simulate_run(scenario, baseline(), 0),
                    Catch::Contains("near_wall.rmap") && Catch::Contains("start"));
}

TEST_CASE("hidden obstacles are invisible to the planner until in sensor range", "[simulation]") {
  Scenario scenario = scenario_on("tests/data/worlds/corridor.rmap", Environment::partially_known);
  scenario.sensor_range = 20;
  std::vector<HiddenBlockProbe::Observation> observations;
  PlannerDescription probe{
      "probe", "", {}, [&observations](PlannerSetup) { return std::make_unique<HiddenBlockProbe>(observations); }};
  const RunRecord record = simulate_run(scenario, probe, 0);
  CHECK(record.success);
  REQUIRE(observations.size() > 10);
  std::size_t appearances = 0;
  for (const auto& seen : observations) {
    // The block [50, 55] x [0, 20] is 10 below the route at y = 30: within 20 of the
    // robot's centre once its x is within sqrt(20^2 - 10^2) of the block's x extent.
    const double dx = std::max({50 - seen.robot_x, 0.0, seen.robot_x - 55});
    const bool in_range = std::hypot(dx, 10.0) <= 20;
    INFO("robot x " << seen.robot_x);
    CHECK(seen.block_known == (in_range || seen.robot_x > 55));
    appearances += seen.appeared;
  }
  CHECK(appearances == 1);
}

TEST_CASE("the baseline reaches the goal on the static maps without contact", "[simulation][baseline]") {
  for (const std::string map : {"data/maps/office.rmap", "data/maps/800.rmap"}) {
    Scenario scenario = scenario_on(map, Environment::static_map);
    int successes = 0;
    for (int run = 0; run < 100; ++run) {
      const RunRecord record = simulate_run(scenario, baseline(), run);
      successes += record.success_without_contact;
      CHECK(record.contacts == 0);
    }
    INFO(map);
    CHECK(successes >= 98);
  }
}

TEST_CASE("a contact counts, stops the robot for a while or ends the run, as the scenario says", "[simulation]") {
  Scenario scenario = dynamic_map1();
  scenario.moving.count = 50;
  // The first run among ten in which the baseline touches a moving obstacle.
  RunRecord counted;
  int run = 0;
  for (; run < 10; ++run) {
    counted = simulate_run(scenario, baseline(), run);
    if (counted.contacts > 0) break;
  }
  REQUIRE(counted.contacts > 0);
  const double first_contact = *counted.first_contact_time;

  scenario.contact = ContactRule::fail;
  const RunRecord failed = simulate_run(scenario, baseline(), run);
  // Everything up to the contact is the same run; it ends in the tick of the contact.
  CHECK_FALSE(failed.success);
  CHECK(failed.contacts == 1);
  CHECK(failed.first_contact_time == first_contact);
  CHECK(failed.ticks == static_cast<std::uint64_t>(std::ceil(first_contact / scenario.tick_seconds)));

  scenario.contact = ContactRule::stop;
  scenario.contact_stop_seconds = 2;
  const RunRecord stopped = simulate_run(scenario, baseline(), run);
  CHECK(stopped.first_contact_time == first_contact);
  // It stood still for the two seconds after its first contact at least.
  CHECK(stopped.stalled_seconds >= counted.stalled_seconds + 2 - 1e-9);
}
