// `replan conform NAME`: the conformance checks (experiments/runner/conformance.h) on one
// planner, a `pass|FAIL  check  detail` line each.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

namespace replan::experiments {

struct ConformOptions {
  std::string planner;
  std::filesystem::path scenarios;  // the bundled scenario files
};

// True when every check passes; throws std::invalid_argument (with a did-you-mean) when no
// planner has that name.
bool run_conform(const ConformOptions& options, std::ostream& out);

}  // namespace replan::experiments
