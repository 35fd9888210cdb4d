#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "experiments/runner/experiment.h"
#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/experiment_runs_file.h"
#include "geometry/base/csv.h"
#include "support/run_rows.h"
#include "support/scratch_folder.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using namespace replan::experiments;
using replan::test_support::contents;

namespace {

fs::path experiment(const std::string& name) {
  return fs::path(REPLAN_SOURCE_DIR) / "tests/data/experiments" / (name + ".toml");
}

const replan::test_support::ScratchFolder scratch("runner-test");

ExperimentOutcome run(const ExperimentOptions& options) {
  std::ostringstream log;
  return run_experiment(options, log, ProgressLine::Style::log_lines);
}

ExperimentOptions options_of(const std::string& name, const fs::path& out) {
  ExperimentOptions options;
  options.files = {experiment(name)};
  options.out = out;
  options.jobs = 2;
  return options;
}

ExperimentOutcome run(const std::string& name, const fs::path& out, std::size_t jobs = 2, bool resume = true) {
  ExperimentOptions options = options_of(name, out);
  options.jobs = jobs;
  options.resume = resume;
  return run(options);
}

// Adds the runs of another experiment to a folder's, as --extend does.
ExperimentOutcome extend(const std::string& name, const fs::path& out) {
  ExperimentOptions options = options_of(name, out);
  options.extend = true;
  return run(options);
}

// The rows sorted: jobs finish in any order.
std::vector<replan::experiments::RunResult> rows_of(const fs::path& folder) {
  auto rows = replan::test_support::results_without_machine_measures(folder);
  std::ranges::sort(rows, {}, &replan::experiments::RunResult::key);
  return rows;
}

void overwrite(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

// The file as a kill leaves it: the header and `rows` complete rows, then half a row.
void cut_after_rows(const fs::path& file, std::size_t rows) {
  const std::string text = contents(file);
  std::size_t end = 0;
  for (std::size_t line = 0; line <= rows; ++line) end = text.find('\n', end) + 1;
  const std::size_t next_end = text.find('\n', end);
  overwrite(file, text.substr(0, end + (next_end - end) / 2));
}

}  // namespace

TEST_CASE("one row per run, the same for one job as for two", "[runner]") {
  const fs::path one_job = scratch.fresh("one-job");
  const fs::path two_jobs = scratch.fresh("two-jobs");
  const ExperimentOutcome outcome = run("tiny", one_job, 1);
  run("tiny", two_jobs, 2);
  CHECK(outcome.planned == 12);
  CHECK(outcome.done == 12);
  CHECK(outcome.failures == 0);
  const auto rows = rows_of(one_job);
  CHECK(rows.size() == 12);
  CHECK(rows == rows_of(two_jobs));
  // The walled goal is never reached; the corridor always is.
  for (const auto& row : rows) {
    CHECK(row.record.success == (row.record.scenario != "tiny-walled-goal"));
    CHECK(row.ok());
  }
}

TEST_CASE("a rerun after a kill mid-row completes the file without duplicating or losing a row", "[runner]") {
  const fs::path uninterrupted = scratch.fresh("uninterrupted");
  run("tiny", uninterrupted);
  const auto expected = rows_of(uninterrupted);
  for (const std::size_t rows_kept : {0, 1, 5, 11}) {
    const fs::path killed = scratch.fresh("killed-" + std::to_string(rows_kept));
    run("tiny", killed);
    cut_after_rows(killed / "runs.csv", rows_kept);
    const ExperimentOutcome resumed = run("tiny", killed);
    CHECK(resumed.skipped == rows_kept);
    CHECK(resumed.done == 12 - rows_kept);
    CHECK(rows_of(killed) == expected);
  }
  // Killed while the header was written.
  const fs::path killed = scratch.fresh("killed-in-header");
  run("tiny", killed);
  overwrite(killed / "runs.csv", contents(killed / "runs.csv").substr(0, 10));
  CHECK(run("tiny", killed).done == 12);
  CHECK(rows_of(killed) == expected);
}

TEST_CASE("a complete folder reruns nothing; --no-resume starts afresh", "[runner]") {
  const fs::path out = scratch.fresh("complete");
  run("tiny", out);
  const auto expected = rows_of(out);
  const ExperimentOutcome again = run("tiny", out);
  CHECK(again.skipped == 12);
  CHECK(again.done == 0);
  CHECK(rows_of(out) == expected);
  const ExperimentOutcome afresh = run("tiny", out, 2, false);
  CHECK(afresh.skipped == 0);
  CHECK(afresh.done == 12);
  CHECK(rows_of(out) == expected);
}

TEST_CASE("an experiment killed at a random point and rerun gives the rows of an uninterrupted one", "[runner]") {
  const fs::path uninterrupted = scratch.fresh("uninterrupted-30");
  run("walled-goal", uninterrupted);
  const fs::path killed = scratch.fresh("sigkill");
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    try {
      run("walled-goal", killed);
    } catch (...) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  // Kill it once a few rows are on disk, or when it has finished.
  int status = 0;
  for (;;) {
    if (::waitpid(child, &status, WNOHANG) == child) break;
    if (std::ranges::count(contents(killed / "runs.csv"), '\n') > 3) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  run("walled-goal", killed);
  CHECK(rows_of(killed) == rows_of(uninterrupted));
}

TEST_CASE("a run that throws is a row with an error status", "[runner]") {
  const fs::path out = scratch.fresh("errors");
  const ExperimentOutcome outcome = run("start-in-wall", out);
  CHECK(outcome.done == 2);
  CHECK(outcome.failures == 2);
  for (const auto& row : read_runs_file(out / "runs.csv")) {
    CHECK_FALSE(row.ok());
    CHECK_THAT(row.value("status"), Catch::StartsWith("error: ") && Catch::Contains("start"));
    CHECK(row.value("seed") == "1");
    CHECK(row.value("success").empty());
  }
  // A failed run is a result like any other: resuming keeps it rather than retrying it.
  const std::string before = contents(out / "runs.csv");
  const ExperimentOutcome resumed = run("start-in-wall", out);
  CHECK(resumed.skipped == 2);
  CHECK(resumed.done == 0);
  CHECK(contents(out / "runs.csv") == before);
}

TEST_CASE("the output folder describes itself", "[runner]") {
  const fs::path out = scratch.fresh("manifest");
  run("tiny", out);
  auto manifest = read_manifest(out);
  REQUIRE(manifest);
  REQUIRE(manifest->experiments.size() == 1);
  CHECK(manifest->experiments[0].contents == contents(experiment("tiny")));
  REQUIRE(manifest->invocations.size() == 1);
  const auto& invocation = manifest->invocations[0];
  CHECK(invocation.command == "experiment");
  CHECK_FALSE(invocation.version.empty());
  CHECK_FALSE(invocation.compiler.empty());
  CHECK_FALSE(invocation.machine.empty());
  CHECK(invocation.started <= invocation.finished);
  CHECK(invocation.jobs == 2);
  CHECK(invocation.runs_done == 12);
  CHECK(invocation.run_timeout_seconds == replan::experiments::RunGuards{}.timeout_seconds);
  CHECK(invocation.run_memory_mib == replan::experiments::RunGuards{}.memory_mib);
  // Every setting, defaults included, and each planner run in the scenario.
  const auto& corridor = manifest->scenarios.at("tiny-corridor");
  CHECK(corridor.keys.at("runs") == "3");
  CHECK(corridor.keys.at("cutoff_seconds") == "5.0");
  CHECK(corridor.keys.at("tick_seconds") == "0.05");
  CHECK(corridor.keys.at("environment") == "\"partially-known\"");
  CHECK(corridor.planners.contains("rrt-connect"));
  CHECK(manifest->scenarios.at("tiny-speeds-200").keys.at("robot_speed") == "200.0");

  // Each invocation records the guards its runs ran under.
  ExperimentOptions rerun;
  rerun.files = {experiment("tiny")};
  rerun.out = out;
  rerun.guards = {12.5, 300};
  std::ostringstream log;
  run_experiment(rerun, log, ProgressLine::Style::log_lines);
  manifest = read_manifest(out);
  REQUIRE(manifest->invocations.size() == 2);
  CHECK(manifest->invocations[1].runs_skipped == 12);
  CHECK(manifest->invocations[1].run_timeout_seconds == 12.5);
  CHECK(manifest->invocations[1].run_memory_mib == 300);
  CHECK(manifest->experiments.size() == 1);
}

TEST_CASE("a folder's runs are not resumed with other settings", "[runner]") {
  const fs::path out = scratch.fresh("changed");
  run("tiny", out);
  const std::string before = contents(out / "runs.csv");
  CHECK_THROWS_WITH(extend("changed-settings", out),
                    Catch::Contains("tiny-corridor") && Catch::Contains("cutoff_seconds was 5.0, now 4.0"));
  CHECK(contents(out / "runs.csv") == before);
}

TEST_CASE("a folder's runs are not resumed by another experiment unless it extends them", "[runner][provenance]") {
  const fs::path out = scratch.fresh("another-experiment");
  run("tiny", out);
  const std::string before = contents(out / "runs.csv");
  CHECK_THROWS_WITH(run("walled-goal", out),
                    Catch::Contains(out.string() + " holds the runs of " + experiment("tiny").string() + "; " +
                                    experiment("walled-goal").string() + " is another experiment") &&
                        Catch::Contains("--extend"));
  CHECK(contents(out / "runs.csv") == before);
  CHECK(read_manifest(out)->experiments.size() == 1);
}

TEST_CASE("a folder's runs are not resumed after the experiment file was edited; a moved one resumes",
          "[runner][provenance]") {
  const fs::path inputs = scratch.fresh("edited-experiment");
  fs::create_directories(inputs);
  const auto copy_experiment = [](const fs::path& to) {
    std::string text = contents(experiment("tiny"));
    // The copy's scenarios are those of the original, wherever it lies.
    const std::string folder = (fs::path(REPLAN_SOURCE_DIR) / "tests/data/experiments").string() + "/";
    for (std::size_t at = text.find("\"scenarios/"); at != std::string::npos; at = text.find("\"scenarios/", at + 1)) {
      text.insert(at + 1, folder);
    }
    std::ofstream(to) << text;
  };
  copy_experiment(inputs / "tiny.toml");
  ExperimentOptions options;
  options.files = {inputs / "tiny.toml"};
  options.out = inputs / "out";
  options.jobs = 2;
  run(options);

  fs::rename(inputs / "tiny.toml", inputs / "moved.toml");
  options.files = {inputs / "moved.toml"};
  CHECK(run(options).skipped == 12);

  std::ofstream(inputs / "moved.toml", std::ios::app) << "# edited\n";
  CHECK_THROWS_WITH(run(options),
                    Catch::Contains("experiment file " + (inputs / "moved.toml").string() +
                                    " changed since its runs were written to " + (inputs / "out").string()));
}

TEST_CASE("a folder's runs are extended by an experiment asking more runs of a scenario", "[runner]") {
  const fs::path out = scratch.fresh("extended");
  run("tiny", out);  // three runs of tiny-walled-goal
  const ExperimentOutcome extended = extend("walled-goal", out);
  CHECK(extended.skipped == 3);
  CHECK(extended.done == 27);
  CHECK(read_manifest(out)->scenarios.at("tiny-walled-goal").keys.at("runs") == "30");
  CHECK(read_runs_file(out / "runs.csv").size() == 12 + 27);
}

TEST_CASE("one experiment at a time writes a folder", "[runner]") {
  const fs::path out = scratch.fresh("locked");
  fs::create_directories(out);
  const RunsFileWriter first(out / "runs.csv", RunsFileWriter::Existing::keep);
  CHECK_THROWS_WITH(RunsFileWriter(out / "runs.csv", RunsFileWriter::Existing::keep), Catch::Contains("in use"));
}

TEST_CASE("CSV fields with commas and quotes read back; line breaks become spaces", "[runner]") {
  using replan::csv_line;
  using replan::split_csv_line;
  const std::vector<std::string> fields{"plain", "a, comma", "a \"quote\"", "", "two\nlines"};
  const std::string line = csv_line(fields);
  CHECK(line == "plain,\"a, comma\",\"a \"\"quote\"\"\",,two lines\n");
  const auto read = split_csv_line(line.substr(0, line.size() - 1));
  REQUIRE(read);
  CHECK(*read == std::vector<std::string>{"plain", "a, comma", "a \"quote\"", "", "two lines"});
  CHECK_FALSE(split_csv_line("\"unclosed"));
  CHECK_FALSE(split_csv_line("\"closed\"text"));
}

namespace {

constexpr const char* corridor_scenario = "map = \"corridor.rmap\"\ncutoff_seconds = 5\n";

// One run of the corridor, from a map, scenario file and experiment file of its own in `inputs`.
ExperimentOptions corridor_experiment(const fs::path& inputs) {
  fs::create_directories(inputs);
  fs::copy_file(fs::path(REPLAN_SOURCE_DIR) / "tests/data/worlds/corridor.rmap", inputs / "corridor.rmap");
  std::ofstream(inputs / "corridor.toml") << corridor_scenario;
  std::ofstream(inputs / "experiment.toml")
      << "scenarios = [\"corridor.toml\"]\nplanners = [\"rrt-connect\"]\nruns = 1\n";
  ExperimentOptions options;
  options.files = {inputs / "experiment.toml"};
  options.out = inputs / "out";
  options.jobs = 1;
  return options;
}

}  // namespace

TEST_CASE("a folder's runs are not resumed after an input file was edited", "[runner][provenance]") {
  const fs::path inputs = scratch.fresh("edited-inputs");
  const ExperimentOptions options = corridor_experiment(inputs);
  std::ostringstream log;
  run_experiment(options, log, ProgressLine::Style::log_lines);
  // The same inputs resume; one byte more in the map does not.
  CHECK_NOTHROW(run_experiment(options, log, ProgressLine::Style::log_lines));
  std::ofstream(inputs / "corridor.rmap", std::ios::app) << "# edited\n";
  CHECK_THROWS_WITH(run_experiment(options, log, ProgressLine::Style::log_lines),
                    Catch::Contains("scenario 'corridor'") && Catch::Contains("content.map was \"fnv1a64:"));
}

TEST_CASE("a resume after the scenario file was edited is refused, naming the file", "[runner][provenance]") {
  const fs::path inputs = scratch.fresh("edited-scenario");
  const ExperimentOptions options = corridor_experiment(inputs);
  std::ostringstream log;
  run_experiment(options, log, ProgressLine::Style::log_lines);
  // A comment changes no setting, only the scenario file's bytes.
  std::ofstream(inputs / "corridor.toml", std::ios::app) << "# edited\n";
  CHECK_THROWS_WITH(run_experiment(options, log, ProgressLine::Style::log_lines),
                    Catch::Contains((inputs / "corridor.toml").string() + " changed: content.scenario was"));
  std::ofstream(inputs / "corridor.toml") << corridor_scenario;
  CHECK_NOTHROW(run_experiment(options, log, ProgressLine::Style::log_lines));
}
