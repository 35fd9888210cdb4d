#include "experiments/cli/conform_command.h"

#include "experiments/runner/conformance.h"
#include "planners/catalogue/make_planner.h"

namespace replan::experiments {

bool run_conform(const ConformOptions& options, std::ostream& out) {
  const ConformanceResult result = check_conformance(planners::planner_named(options.planner), options.scenarios);
  for (const ConformanceCheck& check : result.checks) {
    out << (check.passed ? "pass" : "FAIL") << "  " << check.name << "  " << check.detail << '\n';
  }
  return result.passed();
}

}  // namespace replan::experiments
