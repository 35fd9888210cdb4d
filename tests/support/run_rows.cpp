#include "support/run_rows.h"

namespace replan::test_support {

std::vector<experiments::RunResult> results_without_machine_measures(const std::filesystem::path& folder) {
  std::vector<experiments::RunResult> results = experiments::read_run_results(folder / "runs.csv");
  for (experiments::RunResult& result : results) {
    result.record.planning_cpu_seconds = 0;
    result.record.peak_rss_mib.reset();
  }
  return results;
}

}  // namespace replan::test_support
