#include "support/run_rows.h"

#include "experiments/runner/experiment_runs_file.h"

namespace replan::test_support {

std::vector<std::vector<std::string>> rows_without_cpu_seconds(const std::filesystem::path& folder) {
  const std::size_t cpu_seconds = experiments::runs_file_column("planning_cpu_seconds");
  std::vector<std::vector<std::string>> rows;
  for (auto& row : experiments::read_runs_file(folder / "runs.csv")) {
    row.values[cpu_seconds].clear();
    rows.push_back(std::move(row.values));
  }
  return rows;
}

}  // namespace replan::test_support
