#include "experiments/runner/experiment.h"

#include <algorithm>
#include <thread>

#include "experiments/runner/column_dictionary.h"
#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/experiment_plan.h"
#include "experiments/runner/experiment_runner.h"
#include "experiments/runner/experiment_runs_file.h"
#include "experiments/runner/experiment_shard.h"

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

}  // namespace

ExperimentOutcome run_experiment(const ExperimentOptions& options, std::ostream& log, ProgressLine::Style style) {
  const ExperimentPlan plan(read_all(options.files));
  const ShardSpec shard = options.shard ? parse_shard(*options.shard) : ShardSpec{};
  const std::vector<PlannedRun> share = plan.shard(shard);

  fs::create_directories(options.out);
  RunsFileWriter runs_file(options.out / "runs.csv",
                           options.resume ? RunsFileWriter::Existing::keep : RunsFileWriter::Existing::discard);
  write_column_dictionary(options.out, {{"runs.csv", runs_file_description, &runs_file_dictionary()}});
  Manifest manifest;
  if (options.resume) manifest = read_manifest(options.out).value_or(Manifest{});
  for (const ExperimentFile& experiment : plan.files()) {
    manifest.add_experiment({experiment.file.string(), experiment.contents});
  }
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
  log << "replan: " << counts.done << " runs written to " << (options.out / "runs.csv").string() << " ("
      << counts.failures << " failed), " << outcome.skipped << " already there\n";
  return outcome;
}

}  // namespace replan::experiments
