#include "experiments/runner/experiment.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "experiments/runner/column_dictionary.h"
#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/experiment_plan.h"
#include "experiments/runner/experiment_runner.h"
#include "experiments/runner/experiment_runs_file.h"
#include "experiments/runner/experiment_shard.h"
#include "experiments/sim/replay_page.h"
#include "experiments/sim/simulation.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

std::vector<ExperimentFile> read_all(const std::vector<fs::path>& files) {
  std::vector<ExperimentFile> experiments;
  for (const fs::path& file : files) experiments.push_back(read_experiment_file(file));
  return experiments;
}

std::size_t job_count(std::size_t asked) {
  if (asked > 0) return asked;
  return std::max<std::size_t>(std::thread::hardware_concurrency(), 1);
}

// Letters, digits, '.', '-' and '_' kept, anything else (the ':' of ompl:RRT) as '_'.
std::string file_name_part(const std::string& text) {
  std::string part = text;
  for (char& c : part) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  }
  return part;
}

// The runs the experiment files ask replays of, again in this process with a replay
// recorded: a run is determined by (scenario, planner, run), so in the work clock this is
// the run runs.csv records (in the wall-clock mode, a run like it). A run that cannot be
// replayed is said so in the log, and the others go on.
void write_replays(const ExperimentPlan& plan, const std::vector<PlannedRun>& share, const ExperimentOptions& options,
                   std::ostream& log) {
  std::set<std::tuple<std::string, std::string, int>> wanted;
  for (const ExperimentFile& file : plan.files()) {
    for (const Scenario& scenario : file.scenarios) {
      for (const planners::PlannerDescription* planner : file.planners) {
        for (const int run : file.replays) wanted.insert({scenario.name, planner->name, run});
      }
    }
  }
  const fs::path folder = options.out / "replays";
  std::size_t written = 0;
  for (const PlannedRun& planned : share) {
    if (!wanted.contains({planned.scenario->name, planned.planner->name, planned.run})) continue;
    const fs::path file =
        folder / (file_name_part(planned.scenario->name) + "_" + file_name_part(planned.planner->name) + "_run" +
                  std::to_string(planned.run) + ".html");
    if (options.resume && fs::exists(file)) continue;
    try {
      RunReplay replay;
      RunOutputs outputs;
      outputs.replay = &replay;
      simulate_run(*planned.scenario, *planned.planner, planned.run, outputs);
      fs::create_directories(folder);
      std::ofstream page(file, std::ios::binary | std::ios::trunc);
      write_replay_page(replay, page);
      if (!page.flush()) throw std::runtime_error(file.string() + ": cannot be written");
      ++written;
    } catch (const std::exception& error) {
      log << "replan: no replay of " << planned.planner->name << " on " << planned.scenario->name << ", run "
          << planned.run << ": " << error.what() << '\n';
    }
  }
  if (written > 0) log << "replan: " << written << " replays written to " << folder.string() << '\n';
}

}  // namespace

ExperimentOutcome run_experiment(const ExperimentOptions& options, std::ostream& log, ProgressLine::Style style) {
  const ExperimentPlan plan(read_all(options.files));
  const ShardSpec shard = options.shard ? parse_shard(*options.shard) : ShardSpec{};
  const std::vector<PlannedRun> share = plan.shard(shard);

  std::vector<ManifestExperiment> experiments;
  for (const ExperimentFile& experiment : plan.files())
    experiments.push_back({experiment.file.string(), experiment.contents});
  Manifest manifest;
  if (options.resume) manifest = read_manifest(options.out).value_or(Manifest{});
  if (options.resume && !options.extend && !manifest.experiments.empty()) {
    check_same_experiments(manifest, experiments, options.out);
  }
  for (const ManifestExperiment& experiment : experiments) manifest.add_experiment(experiment);

  fs::create_directories(options.out);
  RunsFileWriter runs_file(options.out / "runs.csv",
                           options.resume ? RunsFileWriter::Existing::keep : RunsFileWriter::Existing::discard);
  write_column_dictionary(options.out, {{"runs.csv", runs_file_description, &runs_file_dictionary()}});
  for (const auto& [name, planners] : plan.planners_by_scenario()) {
    manifest.add_scenario(name, scenario_settings(plan.scenario(name), planners));
  }

  std::vector<PlannedRun> pending;
  for (const PlannedRun& planned : share) {
    if (!runs_file.recorded().contains(planned.key())) pending.push_back(planned);
  }
  ExperimentOutcome outcome;
  outcome.planned = share.size();
  outcome.skipped = share.size() - pending.size();

  ManifestInvocation invocation = start_invocation("experiment");
  invocation.jobs = job_count(options.jobs);
  if (shard.count > 1) invocation.shard = shard.text();
  invocation.runs_planned = outcome.planned;
  invocation.runs_skipped = outcome.skipped;
  invocation.run_timeout_seconds = options.guards.timeout_seconds;
  invocation.run_memory_mib = options.guards.memory_mib;
  manifest.invocations.push_back(invocation);
  write_manifest(manifest, options.out);

  ProgressLine progress(log, outcome.planned, outcome.skipped, style);
  const RunnerCounts counts = run_all(pending, invocation.jobs, options.guards, runs_file, progress);
  outcome.done = counts.done;
  outcome.failures = counts.failures;

  ManifestInvocation& finished = manifest.invocations.back();
  finished.finished = utc_now();
  finished.runs_done = counts.done;
  finished.failures = counts.failures;
  write_manifest(manifest, options.out);
  write_replays(plan, share, options, log);
  log << "replan: " << counts.done << " runs written to " << (options.out / "runs.csv").string() << " ("
      << counts.failures << " failed), " << outcome.skipped << " already there\n";
  return outcome;
}

}  // namespace replan::experiments
