// The two presets a scenario or an experiment chooses with `conditions`.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "experiments/runner/experiment_file.h"
#include "experiments/scenario/conditions.h"
#include "experiments/scenario/scenario_error.h"
#include "experiments/scenario/scenario_reader.h"

namespace {

namespace fs = std::filesystem;
using namespace replan::experiments;

const fs::path source_dir = REPLAN_SOURCE_DIR;

// A scenario file of `text` in its own folder, beside which the test's map is found.
fs::path write_scenario(const std::string& name, const std::string& text) {
  const fs::path folder = fs::temp_directory_path() / "replan_conditions_test";
  fs::create_directories(folder);
  const fs::path file = folder / (name + ".toml");
  std::ofstream(file) << "map = \"" << (source_dir / "tests" / "data" / "maps" / "small.rmap").string() << "\"\n"
                      << text;
  return file;
}

Scenario read_one(const fs::path& file) {
  const std::vector<Scenario> scenarios = read_scenarios(file);
  REQUIRE(scenarios.size() == 1);
  return scenarios.front();
}

void check_error(const fs::path& file, std::size_t line, const std::string& words) {
  try {
    read_scenarios(file);
    FAIL("no error");
  } catch (const ScenarioError& error) {
    CHECK(error.line() == line);
    CHECK_THAT(error.what(), Catch::Matchers::Contains(words));
  }
}

}  // namespace

TEST_CASE("the default preset is today's: one unit per check and look-up, primitives free", "[scenario][conditions]") {
  const Scenario scenario = read_one(write_scenario("plain", ""));
  CHECK(scenario.conditions == Conditions::today);
  CHECK(scenario.robot_speed == 150);
  CHECK(scenario.work_per_tick == 2000);
  CHECK(scenario.work_weights.collision_check == 1);
  CHECK(scenario.work_weights.lookup == 1);
  CHECK(scenario.work_weights.cell_walked == 0);
  CHECK(scenario.work_weights.rectangle_tested == 0);
  CHECK(scenario.work_weights.point_visited == 0);
}

TEST_CASE("the thesis preset weighs primitives and drives fast enough for the thesis's best time",
          "[scenario][conditions]") {
  const Scenario scenario = read_one(write_scenario("thesis", "conditions = \"thesis\"\n"));
  CHECK(scenario.conditions == Conditions::thesis);
  // A 50 ms tick is 50,000 microseconds of the thesis's machine.
  CHECK(scenario.work_per_tick == 50'000);
  CHECK(scenario.work_weights.collision_check == 0);
  CHECK(scenario.work_weights.lookup == 0);
  // Checks cost by their rectangles (what makes map 2 dearer), look-ups by their points.
  CHECK(scenario.work_weights.rectangle_tested > 0);
  CHECK(scenario.work_weights.point_visited > 0);
  // Map 1's shortened path (931.7 units, data/maps/README.md) within the thesis's fastest
  // mean time there (5.7 s at 10 moving obstacles, data/reference/thesis-sweep.csv).
  CHECK(931.7 / scenario.robot_speed <= 5.7);
  // The obstacles keep their fractions of the robot's speed (section 4.1.1).
  CHECK(scenario.moving.min_speed_fraction == 0.10);
  CHECK(scenario.moving.max_speed_fraction == 0.55);
}

TEST_CASE("a key the file sets overrides the preset wherever it stands", "[scenario][conditions]") {
  const Scenario before = read_one(write_scenario("before", "robot_speed = 200\nconditions = \"thesis\"\n"));
  CHECK(before.robot_speed == 200);
  CHECK(before.work_per_tick == 50'000);
  const Scenario after = read_one(write_scenario("after", "conditions = \"thesis\"\nwork_per_tick = 7\n"));
  CHECK(after.work_per_tick == 7);
  CHECK(after.robot_speed != 150);
}

TEST_CASE("a bad preset is refused with its line", "[scenario][conditions]") {
  check_error(write_scenario("unknown", "\nconditions = \"tomorrow\"\n"), 3,
              "conditions must be one of \"today\", \"thesis\"; got \"tomorrow\"");
  check_error(write_scenario("number", "conditions = 2009\n"), 2, "conditions must be a string, got an integer");
  check_error(write_scenario("negative", "[work]\ncell_walked = -1\n"), 3, "work.cell_walked must be a finite number");
}

TEST_CASE("a sweep over the presets gives both, unless it would undo a key the file sets", "[scenario][conditions]") {
  const std::vector<Scenario> both =
      read_scenarios(write_scenario("both", "[sweep]\nkey = \"conditions\"\nvalues = [\"today\", \"thesis\"]\n"));
  REQUIRE(both.size() == 2);
  CHECK(both[0].name == "both-today");
  CHECK(both[0].work_per_tick == 2000);
  CHECK(both[1].name == "both-thesis");
  CHECK(both[1].work_per_tick == 50'000);
  check_error(write_scenario("undo", "robot_speed = 99\n[sweep]\nkey = \"conditions\"\nvalues = [\"thesis\"]\n"), 4,
              "would override robot_speed set on line 2");
}

TEST_CASE("an experiment's preset is the default of its scenarios", "[runner][conditions]") {
  const fs::path folder = fs::temp_directory_path() / "replan_conditions_test";
  const fs::path plain = write_scenario("exp-plain", "");
  const fs::path chosen = write_scenario("exp-chosen", "conditions = \"today\"\n");
  const fs::path experiment = folder / "experiment.toml";
  std::ofstream(experiment) << "scenarios = [\"exp-plain.toml\", \"exp-chosen.toml\"]\nplanners = [\"rrt-connect\"]\n"
                            << "conditions = \"thesis\"\n";
  const ExperimentFile read = read_experiment_file(experiment);
  REQUIRE(read.scenarios.size() == 2);
  CHECK(read.scenarios[0].conditions == Conditions::thesis);
  CHECK(read.scenarios[0].work_per_tick == 50'000);
  CHECK(read.scenarios[1].conditions == Conditions::today);
  CHECK(read.scenarios[1].work_per_tick == 2000);
  std::ofstream(experiment)
      << "scenarios = [\"exp-plain.toml\"]\nplanners = [\"rrt-connect\"]\nconditions = \"2009\"\n";
  try {
    read_experiment_file(experiment);
    FAIL("no error");
  } catch (const ScenarioError& error) {
    CHECK(error.line() == 3);
    CHECK_THAT(error.what(), Catch::Matchers::Contains("conditions must be \"today\" or \"thesis\""));
  }
}
