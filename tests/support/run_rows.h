// An experiment's runs.csv rows as tests compare them.
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/runner/experiment_runs_file.h"

namespace replan::test_support {

// The rows in file order, without the measurements that vary from machine to machine
// (CPU seconds zeroed, memory unmeasured).
std::vector<experiments::RunResult> results_without_machine_measures(const std::filesystem::path& folder);

}  // namespace replan::test_support
