// An experiment's runs.csv rows as tests compare them.
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/runner/experiment_runs_file.h"

namespace replan::test_support {

// The rows in file order, with the one measurement no two runs share (CPU seconds) zeroed.
std::vector<experiments::RunResult> results_without_cpu_seconds(const std::filesystem::path& folder);

}  // namespace replan::test_support
