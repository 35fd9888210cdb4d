#include "experiments/sim/execution_check.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "experiments/scenario/scenario_reader.h"
#include "experiments/sim/simulation.h"
#include "experiments/sim/true_world_setup.h"
#include "geometry/base/number_text.h"
#include "planners/catalogue/planner_catalogue.h"
#include "support/test_files.h"

using replan::experiments::check_execution;
using replan::experiments::ExecutionContact;
using replan::experiments::read_trace;
using replan::experiments::RunOutputs;
using replan::experiments::RunRecord;
using replan::experiments::Scenario;

namespace {

Scenario dynamic_map1() {
  return replan::experiments::read_scenarios(replan::test_support::source("data/scenarios/dynamic-map1.toml")).front();
}

// Runs the simulation with its trace written to `file`.
RunRecord traced_run(const Scenario& scenario, int run, const std::filesystem::path& file) {
  std::ostringstream trace;
  RunOutputs outputs;
  outputs.trace = &trace;
  const RunRecord record =
      replan::experiments::simulate_run(scenario, *replan::planners::find_planner("multistage"), run, outputs);
  std::ofstream(file) << trace.str();
  return record;
}

}  // namespace

TEST_CASE("re-checked from its trace, a run has the contacts its record counts", "[execution-check]") {
  const Scenario scenario = dynamic_map1();
  const auto folder = replan::test_support::fresh_folder("execution-check");
  std::size_t runs_with_contacts = 0;
  for (int run = 0; run < 6; ++run) {
    const auto file = folder / ("run" + std::to_string(run) + ".csv");
    const RunRecord record = traced_run(scenario, run, file);
    const std::vector<ExecutionContact> contacts = check_execution(scenario, run, read_trace(file));
    INFO("run " << run);
    CHECK(contacts.size() == record.contacts);
    if (!contacts.empty()) {
      ++runs_with_contacts;
      REQUIRE(record.first_contact_time);
      CHECK(contacts.front().time == *record.first_contact_time);
      CHECK(contacts.front().moving);
    }
  }
  // The sample holds both kinds of run (runs 0 and 2 touch a moving obstacle).
  CHECK(runs_with_contacts > 0);
  CHECK(runs_with_contacts < 6);
}

TEST_CASE("a trace edited to drive the robot through a wall is caught, with the wall and its depth",
          "[execution-check]") {
  const Scenario scenario = dynamic_map1();
  const auto folder = replan::test_support::fresh_folder("execution-check-wall");
  const auto file = folder / "run1.csv";
  const RunRecord record = traced_run(scenario, 1, file);
  REQUIRE(record.contacts == 0);

  // Tick 1 now ends at the centre of wall 0, reached at the tick's end: no turn point before.
  const replan::geometry::Box wall = replan::experiments::load_true_map(scenario).obstacles[0].box;
  const std::string x = replan::number_text((wall.min.x + wall.max.x) / 2);
  const std::string y = replan::number_text((wall.min.y + wall.max.y) / 2);
  std::ifstream in(file);
  std::ostringstream edited;
  bool tick_edited = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# piece,1,", 0) == 0) continue;
    if (line.rfind("1,", 0) == 0) {
      // tick,time,robot_x,robot_y,... : replace the robot's two fields.
      std::size_t cut = 0;
      for (int comma = 0; comma < 4; ++comma) cut = line.find(',', cut) + 1;
      edited << "# piece,1,1,0.05," << x << ',' << y << '\n';
      line = "1,0.05," + x + ',' + y + ',' + line.substr(cut);
      tick_edited = true;
    }
    edited << line << '\n';
  }
  REQUIRE(tick_edited);
  const auto edited_file = folder / "through-wall.csv";
  std::ofstream(edited_file) << edited.str();

  const std::vector<ExecutionContact> contacts = check_execution(scenario, 1, read_trace(edited_file));
  bool wall_met = false;
  for (const ExecutionContact& contact : contacts) {
    if (contact.obstacle != 0) continue;
    wall_met = true;
    CHECK_FALSE(contact.moving);
    CHECK(contact.time > 0);
    CHECK(contact.time <= 0.1);  // within tick 1 or when leaving the wall in tick 2
    REQUIRE(contact.depth);
    CHECK(*contact.depth > 0);
  }
  CHECK(wall_met);
}

TEST_CASE("a trace of another run is refused", "[execution-check]") {
  const Scenario scenario = dynamic_map1();
  const auto folder = replan::test_support::fresh_folder("execution-check-other");
  const auto file = folder / "run3.csv";
  traced_run(scenario, 3, file);
  CHECK_THROWS_WITH(check_execution(scenario, 4, read_trace(file)), Catch::Contains("not a trace of this run"));
}
