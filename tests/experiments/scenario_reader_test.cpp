#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "experiments/cli/show_defaults_command.h"
#include "experiments/scenario/moving_positions_reader.h"
#include "experiments/scenario/scenario.h"
#include "experiments/scenario/scenario_checks.h"
#include "experiments/scenario/scenario_error.h"
#include "experiments/scenario/scenario_keys.h"
#include "experiments/scenario/scenario_reader.h"
#include "geometry/maps/map_reader.h"

namespace {

namespace fs = std::filesystem;
using namespace replan::experiments;
using replan::geometry::NearestNeighborsKind;

const fs::path source_dir = REPLAN_SOURCE_DIR;

fs::path bundled(const std::string& name) { return source_dir / "data" / "scenarios" / name; }
fs::path test_scenario(const std::string& name) { return source_dir / "tests" / "data" / "scenarios" / name; }
fs::path normal(const fs::path& path) { return path.lexically_normal(); }

Scenario read_one(const fs::path& file) {
  const std::vector<Scenario> scenarios = read_scenarios(file);
  REQUIRE(scenarios.size() == 1);
  return scenarios.front();
}

// Every key of `scenario` as TOML text; equal lists mean equal scenarios, keys-wise.
std::vector<std::string> key_values(const Scenario& scenario) {
  std::vector<std::string> values;
  for (const ScenarioKey& key : scenario_keys()) {
    values.push_back(std::string(key.name) + " = " + key.value_text(scenario).value_or("(unset)"));
  }
  return values;
}

// The scenario a file of only `map`, `environment` and [moving] keys should give.
Scenario expected_scenario(const fs::path& file, const std::string& map, Environment environment) {
  Scenario expected;
  expected.name = file.stem().string();
  expected.source = file;
  expected.map = normal(source_dir / "data" / "maps" / map);
  expected.environment = environment;
  return expected;
}

void check_error(const std::string& name, std::size_t line, const std::string& problem) {
  const fs::path file = test_scenario(name);
  INFO(file);
  try {
    read_scenarios(file);
    FAIL("no ScenarioError thrown; expected line " << line << ": " << problem);
  } catch (const ScenarioError& error) {
    CHECK(error.problem() == problem);
    CHECK(error.line() == line);
    CHECK(error.file() == file.string());
    CHECK(std::string(error.what()) == file.string() + ":" + std::to_string(line) + ": " + problem);
  }
}

std::vector<MovingObstaclePosition> parse_positions(const std::string& text) {
  std::istringstream in(text);
  return replan::experiments::parse_moving_positions(in, "inline.moving.txt");
}

void check_positions_error(const std::string& text, std::size_t line, const std::string& problem) {
  INFO(text);
  try {
    parse_positions(text);
    FAIL("no ScenarioError thrown; expected line " << line << ": " << problem);
  } catch (const ScenarioError& error) {
    CHECK(error.problem() == problem);
    CHECK(error.line() == line);
  }
}

}  // namespace

TEST_CASE("environment and clock names", "[scenario]") {
  CHECK(to_string(Environment::static_map) == "static");
  CHECK(to_string(Environment::dynamic) == "dynamic");
  CHECK(to_string(Environment::partially_known) == "partially-known");
  CHECK(to_string(Environment::unknown) == "unknown");
  CHECK(to_string(ClockMode::work) == "work");
  CHECK(to_string(ClockMode::wall_clock) == "wall-clock");
}

TEST_CASE("every bundled scenario loads with the values its file states", "[scenario]") {
  struct Bundled {
    std::string file;
    std::string map;
    Environment environment;
    int moving_count;
    std::string positions;  // empty: none
  };
  const std::vector<Bundled> cases = {
      {"dynamic-map1.toml", "office.rmap", Environment::dynamic, 30, "office-dynamic.moving.txt"},
      {"dynamic-map2.toml", "800.rmap", Environment::dynamic, 30, "800-dynamic.moving.txt"},
      {"partially-known-map1.toml", "office-partial.rmap", Environment::partially_known, 0, ""},
      {"partially-known-map2.toml", "800-partial.rmap", Environment::partially_known, 0, ""},
      {"unknown-map1.toml", "office.rmap", Environment::unknown, 0, ""},
      {"static-map1.toml", "office.rmap", Environment::static_map, 0, ""},
      {"static-map2.toml", "800.rmap", Environment::static_map, 0, ""},
  };
  for (const Bundled& bundled_case : cases) {
    INFO(bundled_case.file);
    const fs::path file = bundled(bundled_case.file);
    const Scenario scenario = read_one(file);
    Scenario expected = expected_scenario(file, bundled_case.map, bundled_case.environment);
    expected.moving.count = bundled_case.moving_count;
    if (!bundled_case.positions.empty()) {
      expected.moving.positions = normal(source_dir / "data" / "maps" / bundled_case.positions);
    }
    CHECK(key_values(scenario) == key_values(expected));
    CHECK(scenario.name == expected.name);
    CHECK(scenario.source == file);
    CHECK(scenario.planner_parameters.empty());
    // The files they name are the thesis's maps and figures' positions, and they load.
    CHECK(replan::geometry::read_map(scenario.map).start.has_value());
    if (scenario.moving.positions) {
      CHECK(replan::experiments::read_moving_positions(*scenario.moving.positions).size() == 30);
    }
  }
}

TEST_CASE("the moving-obstacle sweep gives one dynamic map 1 per count", "[scenario]") {
  const fs::path file = bundled("sweep-moving-map1.toml");
  const std::vector<Scenario> scenarios = read_scenarios(file);
  REQUIRE(scenarios.size() == 5);
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const int count = 10 * static_cast<int>(i + 1);
    INFO(count);
    Scenario expected = expected_scenario(file, "office.rmap", Environment::dynamic);
    expected.name = "sweep-moving-map1-" + std::to_string(count);
    expected.moving.count = count;
    expected.moving.positions = normal(source_dir / "data" / "maps" / "office-dynamic.moving.txt");
    CHECK(scenarios[i].name == expected.name);
    CHECK(key_values(scenarios[i]) == key_values(expected));
  }
}

TEST_CASE("a sweep varies one key and keeps the rest, planners' settings included", "[scenario]") {
  const std::vector<Scenario> scenarios = read_scenarios(test_scenario("sweep_ticks.toml"));
  REQUIRE(scenarios.size() == 3);
  CHECK(scenarios[0].name == "ticks-0.05");
  CHECK(scenarios[1].name == "ticks-0.1");
  CHECK(scenarios[2].name == "ticks-0.25");
  CHECK(scenarios[0].tick_seconds == 0.05);
  CHECK(scenarios[1].tick_seconds == 0.1);
  CHECK(scenarios[2].tick_seconds == 0.25);
  for (const Scenario& scenario : scenarios) {
    CHECK(scenario.runs == 7);
    CHECK(scenario.map == normal(source_dir / "tests" / "data" / "maps" / "small.rmap"));
    REQUIRE(scenario.planner_parameters.count("drrt") == 1);
    CHECK(std::get<double>(scenario.planner_parameters.at("drrt").at("waypoint_probability").value) == 0.4);
  }
}

TEST_CASE("every key lands in its own field", "[scenario]") {
  const fs::path file = test_scenario("every_key.toml");
  const Scenario scenario = read_one(file);
  CHECK(scenario.name == "everything");
  CHECK(scenario.source == file);
  CHECK(scenario.map == normal(source_dir / "tests" / "data" / "maps" / "small.rmap"));
  CHECK(scenario.environment == Environment::dynamic);
  CHECK(scenario.robot_speed == 120.5);
  CHECK(scenario.robot_half_size == 0.25);
  CHECK(scenario.sensor_range == 0);
  CHECK(scenario.tick_seconds == 0.1);
  CHECK(scenario.clock == ClockMode::wall_clock);
  CHECK(scenario.work_per_tick == 5000);
  CHECK(scenario.conditions == Conditions::thesis);
  CHECK(scenario.work_weights.collision_check == 0.5);
  CHECK(scenario.work_weights.cell_walked == 2);
  CHECK(scenario.work_weights.rectangle_tested == 3);
  CHECK(scenario.work_weights.lookup == 4);
  CHECK(scenario.work_weights.point_visited == 5);
  CHECK(scenario.wall_seconds_per_tick == 0.02);
  CHECK(scenario.cutoff_seconds == 60);
  CHECK(scenario.contact == ContactRule::stop);
  CHECK(scenario.contact_stop_seconds == 0.5);
  CHECK(scenario.runs == 3);
  CHECK(scenario.seed == 42);
  CHECK(scenario.nearest_neighbors == NearestNeighborsKind::kd_tree);
  CHECK(scenario.moving.count == 4);
  CHECK(scenario.moving.half_size == 2.5);
  CHECK(scenario.moving.min_speed_fraction == 0);
  CHECK(scenario.moving.max_speed_fraction == 1.5);
  CHECK(scenario.moving.mean_run_seconds == 2);
  CHECK(scenario.moving.speed_scale == 2);
  CHECK(scenario.moving.positions == normal(source_dir / "tests" / "data" / "scenarios" / "small.moving.txt"));

  REQUIRE(scenario.planner_parameters.size() == 2);
  const auto& multi_stage = scenario.planner_parameters.at("multi-stage");
  REQUIRE(multi_stage.size() == 2);
  CHECK(std::get<std::int64_t>(multi_stage.at("restart_seconds").value) == 1);
  CHECK(multi_stage.at("restart_seconds").line == 31);
  CHECK(std::get<bool>(multi_stage.at("verbose").value));
  CHECK(multi_stage.at("verbose").line == 32);
  const auto& drrt = scenario.planner_parameters.at("drrt");
  CHECK(std::get<double>(drrt.at("waypoint_probability").value) == 0.4);
  CHECK(drrt.at("waypoint_probability").line == 35);
  CHECK(std::get<std::string>(drrt.at("variant").value) == "adv");
  CHECK(drrt.at("variant").line == 36);
  // Every key differs from its default, so each key was checked above.
  const std::vector<std::string> read = key_values(scenario);
  const std::vector<std::string> defaults = key_values(Scenario{});
  for (std::size_t i = 0; i < read.size(); ++i) CHECK(read[i] != defaults[i]);
}

TEST_CASE("the printed defaults read back as the default scenario", "[scenario]") {
  std::ostringstream printed;
  replan::experiments::show_defaults(printed);
  const std::string text = printed.str();
  const fs::path file = fs::temp_directory_path() / "replan_scenario_reader_test_defaults.toml";
  std::ofstream(file) << text;

  const Scenario scenario = read_one(file);
  CHECK(scenario.name == "replan_scenario_reader_test_defaults");
  Scenario defaults;
  defaults.name = scenario.name;  // unset by default: the file's stem
  CHECK(key_values(scenario) == key_values(defaults));
  CHECK(scenario.map.empty());
  CHECK(!scenario.robot_half_size);
  CHECK(!scenario.moving.positions);
  CHECK(scenario.planner_parameters.empty());
  // Each key is shown, set or commented out, after its meaning.
  for (const ScenarioKey& key : scenario_keys()) {
    INFO(key.name);
    const std::string leaf(key.name.substr(key.name.rfind('.') + 1));
    const bool shown =
        text.find("\n" + leaf + " = ") != std::string::npos || text.find("\n# " + leaf + " = ") != std::string::npos;
    CHECK(shown);
    CHECK_FALSE(key.meaning.empty());
  }
  fs::remove(file);
}

TEST_CASE("key names are unique and dotted names find their tables", "[scenario]") {
  for (const ScenarioKey& key : scenario_keys()) {
    INFO(key.name);
    CHECK(replan::experiments::find_scenario_key(key.name) == &key);
  }
  CHECK(replan::experiments::find_scenario_key("moving") == nullptr);
  CHECK(replan::experiments::is_key_table("moving"));
  CHECK_FALSE(replan::experiments::is_key_table("mov"));
  CHECK_FALSE(replan::experiments::is_key_table("robot_speed"));
}

TEST_CASE("malformed scenarios name the file, the line and the problem", "[scenario]") {
  const std::string nowhere_map = normal(source_dir / "tests" / "data" / "maps" / "nowhere.rmap").string();
  const std::string nowhere_positions =
      normal(source_dir / "tests" / "data" / "scenarios" / "nowhere.moving.txt").string();
  check_error("unknown_key.toml", 3, "unknown key 'robot_sped' (did you mean 'robot_speed'?)");
  check_error("unknown_key_in_table.toml", 5, "unknown key 'moving.colour' (`replan show-defaults` lists every key)");
  check_error("wrong_type.toml", 4, "robot_speed must be a number, got a string");
  check_error("nan.toml", 3, "tick_seconds must be a finite number > 0, got nan");
  check_error("negative_speed.toml", 3, "robot_speed must be a finite number > 0, got -150");
  check_error("unknown_environment.toml", 3,
              "environment must be one of \"static\", \"dynamic\", \"partially-known\", \"unknown\"; got \"dynamik\"");
  check_error("missing_map.toml", 3, "map names no existing file: '" + nowhere_map + "'");
  check_error("missing_positions.toml", 6, "moving.positions names no existing file: '" + nowhere_positions + "'");
  check_error("moving_in_static.toml", 5,
              "moving.count is 5 but environment is \"partially-known\": only a \"dynamic\" environment has moving "
              "obstacles");
  check_error("reversed_fractions.toml", 5, "moving.min_speed_fraction 0.3 exceeds moving.max_speed_fraction 0.2");
  check_error("runs_not_integer.toml", 3, "runs must be an integer, got a float");
  check_error("moving_not_table.toml", 3, "'moving' must be a table ([moving])");
  check_error("array_value.toml", 3, "sensor_range must be a single value, got an array");
  check_error("sweep_unknown_key.toml", 5, "sweep over an unknown key 'moving.cnt' (did you mean 'moving.count'?)");
  check_error("sweep_also_set.toml", 7, "moving.count is swept here and also set on line 4");
  check_error("sweep_bad_value.toml", 9, "tick_seconds must be a finite number > 0, got 0");
  check_error("sweep_repeated_value.toml", 7, "sweep repeats the value 20");
  check_error("sweep_conflict.toml", 7,
              "moving.count is 3 but environment is \"static\": only a \"dynamic\" environment has moving obstacles");
}

TEST_CASE("a TOML syntax error gives toml++'s line", "[scenario]") {
  const fs::path file = test_scenario("syntax_error.toml");
  try {
    read_scenarios(file);
    FAIL("no ScenarioError thrown");
  } catch (const ScenarioError& error) {
    CHECK(error.line() == 3);
    CHECK_FALSE(error.problem().empty());
    CHECK(std::string(error.what()).starts_with(file.string() + ":3: "));
  }
}

TEST_CASE("a scenario file that cannot be opened is named without a line", "[scenario]") {
  const fs::path file = test_scenario("nowhere.toml");
  try {
    read_scenarios(file);
    FAIL("no ScenarioError thrown");
  } catch (const ScenarioError& error) {
    CHECK(error.line() == 0);
    CHECK(std::string(error.what()) == file.string() + ": cannot open the file");
  }
}

TEST_CASE("moving positions: one square a line, comments and blank lines skipped", "[scenario]") {
  const std::vector<MovingObstaclePosition> positions =
      replan::experiments::read_moving_positions(test_scenario("small.moving.txt"));
  REQUIRE(positions.size() == 3);
  CHECK(positions[0].centre == replan::geometry::Point{3, 8});
  CHECK(positions[0].half_size == 0.5);
  CHECK(positions[1].centre == replan::geometry::Point{8.25, 8});
  CHECK(positions[2].centre == replan::geometry::Point{17, 6});
  CHECK(positions[2].half_size == 1);
  CHECK(parse_positions("# nothing\n\n").empty());
}

TEST_CASE("moving positions: bad lines name their line", "[scenario]") {
  check_positions_error("1 2 5\n1 2\n", 2, "expected 3 numbers 'x y half_size', got 2 fields");
  check_positions_error("# x y half_size\n1 nan 5\n", 2, "y: 'nan' is not finite (NaN or infinity)");
  check_positions_error("1 2 5x\n", 1, "half_size: '5x' is not a number");
  check_positions_error("\n\n1 2 0\n", 3, "half_size must be > 0, got 0");
  check_positions_error("1 2 3 4\n", 1, "expected 3 numbers 'x y half_size', got 4 fields");
}

TEST_CASE("values that would make a run endless or unbounded are refused", "[scenario]") {
  check_error("tiny_tick.toml", 3, "cutoff_seconds 300.0 at tick_seconds 1e-09 is more than 10000000 ticks a run");
  check_error("tiny_mean_run.toml", 6,
              "moving.mean_run_seconds 1e-300 is under 1/1000 of tick_seconds 0.05: each obstacle would draw that many "
              "heading changes a tick");
  check_error("many_moving.toml", 5, "moving.count must be at most 10000, got 10000000");
  check_error("many_runs.toml", 3, "runs must be at most 1000000, got 2147483647");
  check_error("huge_wall_tick.toml", 4, "wall_seconds_per_tick must be at most 1e+06, got 1e+10");
}

TEST_CASE("scenario sanity: refusals name the file and line", "[scenario][sanity]") {
  check_error("dynamic_without_moving.toml", 3,
              "environment is \"dynamic\" but moving.count is 0: set the number of moving obstacles, or use "
              "environment = \"static\"");
  const std::string map = normal(source_dir / "tests" / "data" / "maps" / "rect_outside.rmap").string();
  check_error("rect_outside.toml", 2,
              map + ": rectangle 0 from (18, 4) to (25, 6) reaches outside the map's bounds (0, 0) to (20, 10)");
}

TEST_CASE("scenario sanity: a walled-off goal is warned of, a reachable one is not", "[scenario][sanity]") {
  const fs::path experiments = source_dir / "tests" / "data" / "experiments" / "scenarios";
  const auto walled = replan::experiments::check_scenario_sanity(read_one(experiments / "tiny-walled-goal.toml"));
  CHECK_FALSE(walled.refusal);
  REQUIRE(walled.warnings.size() == 1);
  CHECK(walled.warnings[0].problem.find("the goal (80, 20) cannot be reached from the start (5, 20)") !=
        std::string::npos);
  const auto open = replan::experiments::check_scenario_sanity(read_one(experiments / "tiny-corridor.toml"));
  CHECK_FALSE(open.refusal);
  CHECK(open.warnings.empty());
  for (const char* name : {"static-map1.toml", "static-map2.toml", "dynamic-map1.toml", "unknown-map1.toml"}) {
    CAPTURE(name);
    const auto bundled_check = replan::experiments::check_scenario_sanity(read_one(bundled(name)));
    CHECK_FALSE(bundled_check.refusal);
    CHECK(bundled_check.warnings.empty());
  }
}
