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

// The exit status: 0 when every check passes, 1 when one fails, 2 (with a message on
// `errors`) when no planner has that name.
int run_conform(const ConformOptions& options, std::ostream& out, std::ostream& errors);

}  // namespace replan::experiments
