#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include "experiments/runner/child_process.h"
#include "experiments/runner/experiment_file.h"
#include "experiments/runner/experiment_runner.h"
#include "experiments/runner/experiment_runs_file.h"
#include "support/misbehaving_planners.h"
#include "support/scratch_folder.h"

namespace fs = std::filesystem;
using namespace replan::experiments;
using namespace replan::testing;

namespace {

const replan::test_support::ScratchFolder scratch("runner-guards-test");

// Three well-behaved runs of the tiny corridor (a few milliseconds each) and one run of
// each misbehaving planner the build can guard against.
class GuardedExperiment {
 public:
  GuardedExperiment()
      : experiment_(replan::experiments::read_experiment_file(fs::path(REPLAN_SOURCE_DIR) /
                                                              "tests/data/experiments/tiny.toml")) {
    const auto corridor =
        std::ranges::find(experiment_.scenarios, std::string("tiny-corridor"), &replan::experiments::Scenario::name);
    REQUIRE(corridor != experiment_.scenarios.end());
    std::vector<Misbehaviour> faults{Misbehaviour::segfault, Misbehaviour::endless_loop, Misbehaviour::exit};
    // Without an address-space limit it would take the machine's memory.
    if (replan::experiments::address_space_limit_supported()) faults.push_back(Misbehaviour::unbounded_allocation);
    for (const Misbehaviour fault : faults) planners_.push_back(misbehaving_planner(fault));
    for (int run = 0; run < 3; ++run) runs_.push_back({&*corridor, experiment_.planners.front(), run});
    for (const auto& planner : planners_) runs_.push_back({&*corridor, &planner, 0});
  }

  GuardedExperiment(const GuardedExperiment&) = delete;  // runs point into it
  GuardedExperiment& operator=(const GuardedExperiment&) = delete;

  const std::vector<PlannedRun>& runs() const { return runs_; }
  std::size_t misbehaving() const { return planners_.size(); }

  // The rows of runs.csv by key, after running them all on `jobs` with a one-second limit.
  std::map<replan::experiments::RunKey, replan::experiments::RunRow> run(const std::string& folder_name,
                                                                         std::size_t jobs) const {
    const fs::path folder = scratch.root() / folder_name;
    fs::create_directories(folder);
    {
      RunsFileWriter out(folder / "runs.csv", RunsFileWriter::Existing::discard);
      std::ostringstream log;
      replan::experiments::ProgressLine progress(log, runs_.size(), 0,
                                                 replan::experiments::ProgressLine::Style::log_lines);
      const auto counts = replan::experiments::run_all(runs_, jobs, guards, out, progress);
      CHECK(counts.done == runs_.size());
      CHECK(counts.failures == planners_.size());
    }
    std::map<replan::experiments::RunKey, replan::experiments::RunRow> rows;
    for (auto& row : replan::experiments::read_runs_file(folder / "runs.csv")) rows.emplace(row.key(), row);
    return rows;
  }

  const RunGuards guards{1, 512};

 private:
  replan::experiments::ExperimentFile experiment_;
  std::vector<replan::planners::PlannerDescription> planners_;
  std::vector<PlannedRun> runs_;
};

// A failed run's status; its row keeps the scenario's seed and no measurement.
std::string status_of(const std::map<replan::experiments::RunKey, replan::experiments::RunRow>& rows,
                      Misbehaviour fault, const GuardedExperiment& experiment) {
  const auto row = rows.find({"tiny-corridor", misbehaving_planner(fault).name, 0});
  REQUIRE(row != rows.end());
  CHECK(row->second.value("seed") == std::to_string(experiment.runs().front().scenario->seed));
  CHECK(row->second.value("success").empty());
  CHECK(row->second.value("ticks").empty());
  CHECK(row->second.value("peak_rss_mib").empty());
  return row->second.value("status");
}

std::vector<std::string> without_machine_measures(std::vector<std::string> values) {
  values[replan::experiments::runs_file_column("planning_cpu_seconds")].clear();
  values[replan::experiments::runs_file_column("peak_rss_mib")].clear();
  return values;
}

}  // namespace

TEST_CASE("a run that crashes, never ends or allocates without bound is recorded; the others complete", "[runner]") {
  const GuardedExperiment experiment;
  const auto started = std::chrono::steady_clock::now();
  const auto rows = experiment.run("two-jobs", 2);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;
  REQUIRE(rows.size() == experiment.runs().size());

  // The well-behaved runs are those a run in this process gives.
  for (int run = 0; run < 3; ++run) {
    const PlannedRun& planned = experiment.runs()[static_cast<std::size_t>(run)];
    const auto& row = rows.at(planned.key());
    CHECK(row.ok());
    CHECK(row.value("success") == "true");
    // Measured in the run's own process; a run in this process leaves it unmeasured.
    CHECK(std::stod(row.value("peak_rss_mib")) > 0);
    CHECK(replan::experiments::run_row(planned).value("peak_rss_mib").empty());
    CHECK(without_machine_measures(row.values) ==
          without_machine_measures(replan::experiments::run_row(planned).values));
  }
  CHECK(status_of(rows, Misbehaviour::segfault, experiment) == "crashed: SIGSEGV (Segmentation fault)");
  CHECK(status_of(rows, Misbehaviour::endless_loop, experiment) == "timeout: killed after 1 s of wall-clock time");
  CHECK(status_of(rows, Misbehaviour::exit, experiment) == "crashed: exited with status 3 without writing its row");
  if (replan::experiments::address_space_limit_supported()) {
    CHECK(status_of(rows, Misbehaviour::unbounded_allocation, experiment) == "error: out of memory");
  } else {
    WARN("no address-space limit under AddressSanitizer: the unbounded allocation is not run");
  }
  // The endless run was given its second, and killed soon after.
  CHECK(elapsed.count() >= 1);
  CHECK(elapsed.count() < 30);
}

TEST_CASE("failed runs give the same rows for one job as for three", "[runner]") {
  const GuardedExperiment experiment;
  const auto one_job = experiment.run("one-job", 1);
  const auto three_jobs = experiment.run("three-jobs", 3);
  REQUIRE(one_job.size() == three_jobs.size());
  for (const auto& [key, row] : one_job) {
    INFO(key.planner << " run " << key.run);
    CHECK(without_machine_measures(row.values) == without_machine_measures(three_jobs.at(key).values));
  }
}
