#include "experiments/runner/merge.h"

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

// The first column in which two rows of the same run differ, if any but the CPU time and
// memory, which vary from machine to machine.
std::optional<std::string> differing_column(const RunRow& a, const RunRow& b) {
  const std::size_t cpu_seconds = runs_file_column("planning_cpu_seconds");
  const std::size_t memory = runs_file_column("peak_rss_mib");
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    if (i != cpu_seconds && i != memory && a.values[i] != b.values[i]) return runs_file_columns()[i];
  }
  return std::nullopt;
}

}  // namespace

MergeOutcome merge_folders(const fs::path& out, const std::vector<fs::path>& folders) {
  if (fs::exists(out / "runs.csv")) throw std::runtime_error(out.string() + " already holds a runs.csv");
  Manifest merged;
  ManifestInvocation invocation = start_invocation("merge");
  std::map<RunKey, std::pair<RunRow, fs::path>> rows;
  MergeOutcome outcome;
  for (const fs::path& folder : folders) {
    const std::optional<Manifest> manifest = read_manifest(folder);
    if (!manifest) throw std::runtime_error(folder.string() + " holds no manifest.toml: not an experiment's folder");
    merged.add(*manifest);
    for (RunRow& row : read_runs_file(folder / "runs.csv")) {
      RunKey key = row.key();
      const auto [known, added] = rows.try_emplace(key, std::move(row), folder);
      if (added) continue;
      if (const std::optional<std::string> column = differing_column(known->second.first, row)) {
        throw std::runtime_error("run " + std::to_string(key.run) + " of " + key.planner + " in " + key.scenario +
                                 " differs between " + known->second.second.string() + " and " + folder.string() +
                                 " (column " + *column + ")");
      }
      ++outcome.duplicates;
    }
    invocation.sources.push_back(fs::absolute(folder).lexically_normal().string());
  }
  std::vector<RunRow> sorted;
  for (auto& [key, entry] : rows) {
    if (!entry.first.ok()) ++invocation.failures;
    sorted.push_back(std::move(entry.first));
  }
  outcome.rows = sorted.size();
  invocation.runs_done = sorted.size();
  invocation.finished = utc_now();
  merged.invocations.push_back(invocation);
  fs::create_directories(out);
  write_runs_file(out / "runs.csv", sorted);
  write_manifest(merged, out);
  return outcome;
}

}  // namespace replan::experiments
