#include "experiments/runner/experiment_file.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "experiments/runner/experiment.h"
#include "experiments/scenario/scenario_error.h"

namespace fs = std::filesystem;
using namespace replan::experiments;

namespace {

fs::path experiment(const std::string& name) {
  return fs::path(REPLAN_SOURCE_DIR) / "tests/data/experiments" / (name + ".toml");
}

// The error's file (by name), line and problem.
void check_refused(const std::string& name, const std::string& file, std::size_t line, const std::string& problem) {
  try {
    read_experiment_file(experiment(name));
    FAIL("read " << name);
  } catch (const ScenarioError& error) {
    CHECK(fs::path(error.file()).filename() == file);
    CHECK(error.line() == line);
    CHECK_THAT(error.problem(), Catch::Contains(problem));
  }
}

}  // namespace

TEST_CASE("an experiment file names its scenarios, a sweep standing for all of its own", "[runner]") {
  const auto tiny = read_experiment_file(experiment("tiny"));
  CHECK(tiny.name == "tiny");
  CHECK(tiny.file.is_absolute());
  CHECK_THAT(tiny.contents, Catch::Contains("planners = [\"rrt-connect\"]"));
  REQUIRE(tiny.planners.size() == 1);
  CHECK(tiny.planners[0]->name == "rrt-connect");
  std::vector<std::string> names;
  for (const auto& scenario : tiny.scenarios) {
    names.push_back(scenario.name);
    CHECK(scenario.runs == 3);  // the experiment's runs override the scenarios'
  }
  CHECK(names == std::vector<std::string>{"tiny-corridor", "tiny-walled-goal", "tiny-speeds-100", "tiny-speeds-200"});
}

TEST_CASE("the name defaults to the file's and the runs to the scenarios'", "[runner]") {
  const auto experiment_file = read_experiment_file(experiment("start-in-wall"));
  CHECK(experiment_file.name == "start-in-wall");
  const auto unchanged = read_experiment_file(experiment("walled-goal"));
  CHECK(unchanged.scenarios.at(0).runs == 30);
}

TEST_CASE("malformed experiment files are refused with their file and line", "[runner]") {
  check_refused("unknown-key", "unknown-key.toml", 3, "unknown key 'run'");
  check_refused("unknown-planner", "unknown-planner.toml", 3, "no planner named 'rrt-magic'");
  check_refused("missing-scenario", "missing-scenario.toml", 2, "no-such-scenario.toml does not exist");
  check_refused("no-planners", "no-planners.toml", 0, "needs planners");
  // A scenario file that does not read is reported at its own line.
  check_refused("bad-scenario", "unknown_key.toml", 3, "robot_sped");
}

TEST_CASE("a malformed experiment file is refused before any run starts", "[runner]") {
  const fs::path out = fs::temp_directory_path() / ("replan-refused-" + std::to_string(::getpid()));
  fs::remove_all(out);
  ExperimentOptions options;
  options.files = {experiment("tiny"), experiment("unknown-planner")};
  options.out = out;
  std::ostringstream log;
  CHECK_THROWS_AS(run_experiment(options, log, ProgressLine::Style::log_lines), ScenarioError);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("an experiment's replays are written as pages of the runs asked for", "[runner][replay]") {
  const auto replays = read_experiment_file(experiment("tiny-replays"));
  CHECK(replays.replays == std::vector<int>{2, 0});
  check_refused("replay-out-of-range", "replay-out-of-range.toml", 4,
                "replays asks for run 3, but scenario tiny-corridor has runs 0..2");

  const fs::path out = fs::temp_directory_path() / ("replan-replays-" + std::to_string(::getpid()));
  fs::remove_all(out);
  ExperimentOptions options;
  options.files = {experiment("tiny-replays")};
  options.out = out;
  options.jobs = 1;
  std::ostringstream log;
  replan::experiments::run_experiment(options, log, ProgressLine::Style::log_lines);
  std::vector<std::string> pages;
  for (const auto& entry : fs::directory_iterator(out / "replays")) pages.push_back(entry.path().filename().string());
  std::ranges::sort(pages);
  // Runs 0 and 2 of each of the three scenarios (the sweep is two), and nothing else.
  CHECK(pages ==
        std::vector<std::string>{"tiny-corridor_rrt-connect_run0.html", "tiny-corridor_rrt-connect_run2.html",
                                 "tiny-speeds-100_rrt-connect_run0.html", "tiny-speeds-100_rrt-connect_run2.html",
                                 "tiny-speeds-200_rrt-connect_run0.html", "tiny-speeds-200_rrt-connect_run2.html"});
  std::ifstream page(out / "replays" / "tiny-speeds-200_rrt-connect_run2.html");
  const std::string text{std::istreambuf_iterator<char>(page), std::istreambuf_iterator<char>()};
  CHECK_THAT(text, Catch::StartsWith("<!DOCTYPE html>"));
  CHECK_THAT(text, Catch::Contains("\"title\":\"rrt-connect on tiny-speeds-200, run 2\""));
  CHECK_THAT(log.str(), Catch::Contains("6 replays written to"));
  fs::remove_all(out);
}
