#include "experiments/runner/cell_identity.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <sstream>

#include "experiments/runner/experiment_file.h"
#include "experiments/runner/experiment_runner.h"
#include "experiments/runner/experiment_runs_file.h"
#include "planners/mprrt/mprrt.h"
#include "support/misbehaving_planners.h"
#include "support/scratch_folder.h"

namespace fs = std::filesystem;
using namespace replan::experiments;

namespace {

const replan::test_support::ScratchFolder scratch("cell-identity-test");

ExperimentFile tiny() { return read_experiment_file(fs::path(REPLAN_SOURCE_DIR) / "tests/data/experiments/tiny.toml"); }

Scenario corridor(const ExperimentFile& experiment) {
  const auto found = std::ranges::find(experiment.scenarios, std::string("tiny-corridor"), &Scenario::name);
  REQUIRE(found != experiment.scenarios.end());
  return *found;
}

std::map<RunKey, RunRow> run_all_into(const std::string& folder_name, const std::vector<PlannedRun>& runs) {
  const fs::path folder = scratch.root() / folder_name;
  fs::create_directories(folder);
  {
    RunsFileWriter out(folder / "runs.csv", RunsFileWriter::Existing::discard);
    std::ostringstream log;
    ProgressLine progress(log, runs.size(), 0, ProgressLine::Style::log_lines);
    const RunnerCounts counts = run_all(runs, 2, RunGuards{}, out, progress);
    CHECK(counts.done == runs.size());
  }
  std::map<RunKey, RunRow> rows;
  for (auto& row : read_runs_file(folder / "runs.csv")) rows.emplace(row.key(), row);
  return rows;
}

}  // namespace

TEST_CASE("a cell's identity ignores the scenario's name and run count, and nothing that decides the run",
          "[runner][identity]") {
  const ExperimentFile experiment = tiny();
  const Scenario original = corridor(experiment);
  const auto* planner = experiment.planners.front();
  const auto identity = [&](const Scenario& scenario) { return cell_identity(scenario, *planner); };

  Scenario renamed = original;
  renamed.name = "another-name";
  renamed.runs = original.runs + 7;
  CHECK(identity(renamed) == identity(original));

  Scenario reseeded = original;
  reseeded.seed = original.seed + 1;
  CHECK(identity(reseeded) != identity(original));

  Scenario slower = original;
  slower.robot_speed = original.robot_speed / 2;
  CHECK(identity(slower) != identity(original));

  Scenario other_map = original;
  other_map.map = fs::path(REPLAN_SOURCE_DIR) / "data/maps/office.rmap";
  CHECK(identity(other_map) != identity(original));

  // The same map reached by another spelling of its path is the same map.
  Scenario same_map = original;
  same_map.map = original.map.parent_path() / "." / original.map.filename();
  CHECK(identity(same_map) == identity(original));

  // A planner's parameters count by value: the default set explicitly is the default.
  const auto mprrt = replan::planners::mprrt_adv_description();
  const auto mprrt_identity = [&](const Scenario& scenario) { return cell_identity(scenario, mprrt); };
  Scenario tuned = original;
  tuned.planner_parameters["mprrt-adv"]["forest_probability"] = {0.25, 1};
  CHECK(mprrt_identity(tuned) != mprrt_identity(original));
  Scenario default_given = original;
  default_given.planner_parameters["mprrt-adv"]["forest_probability"] = {0.1, 1};
  CHECK(mprrt_identity(default_given) == mprrt_identity(original));
  CHECK(mprrt_identity(original) != identity(original));
}

TEST_CASE("identical runs under two names are run once and give one row under each name", "[runner][identity]") {
  const ExperimentFile experiment = tiny();
  const Scenario original = corridor(experiment);
  Scenario renamed = original;
  renamed.name = "tiny-corridor-again";
  Scenario reseeded = original;
  reseeded.name = "tiny-corridor-reseeded";
  reseeded.seed = original.seed + 1;
  const auto* planner = experiment.planners.front();
  const auto rows = run_all_into("once", {{&original, planner, 0}, {&renamed, planner, 0}, {&reseeded, planner, 0}});
  REQUIRE(rows.size() == 3);
  const RunRow& first = rows.at({original.name, planner->name, 0});
  const RunRow& copy = rows.at({renamed.name, planner->name, 0});
  CHECK(first.ok());
  // Run once: even the measured CPU seconds, which two runs would not repeat to the
  // nanosecond, are the same.
  std::vector<std::string> expected = first.values;
  expected[runs_file_column("scenario")] = renamed.name;
  CHECK(copy.values == expected);
  CHECK(rows.at({reseeded.name, planner->name, 0}).value("seed") == std::to_string(reseeded.seed));
}

TEST_CASE("a failed run is not taken for an identical one, which runs itself", "[runner][identity]") {
  const ExperimentFile experiment = tiny();
  const Scenario original = corridor(experiment);
  Scenario renamed = original;
  renamed.name = "tiny-corridor-again";
  const auto planner = replan::testing::misbehaving_planner(replan::testing::Misbehaviour::segfault);
  const auto rows = run_all_into("failed", {{&original, &planner, 0}, {&renamed, &planner, 0}});
  REQUIRE(rows.size() == 2);
  for (const auto& [key, row] : rows) CHECK(row.value("status").starts_with(status_crashed_prefix));
}
