#include "experiments/cli/conform_command.h"

#include <stdexcept>

#include "experiments/runner/conformance.h"
#include "planners/catalogue/planner_catalogue.h"

namespace replan::experiments {

int run_conform(const ConformOptions& options, std::ostream& out, std::ostream& errors) {
  const planners::PlannerDescription* planner = nullptr;
  try {
    planner = planners::find_planner(options.planner);
  } catch (const std::invalid_argument& error) {  // an ompl: name OMPL does not offer here
    errors << "replan: error: " << error.what() << '\n';
    return 2;
  }
  if (!planner) {
    errors << "replan: error: no planner named '" << options.planner << "' (replan list-planners lists them)\n";
    return 2;
  }
  const ConformanceResult result = check_conformance(*planner, options.scenarios);
  for (const ConformanceCheck& check : result.checks) {
    out << (check.passed ? "pass" : "FAIL") << "  " << check.name << "  " << check.detail << '\n';
  }
  return result.passed() ? 0 : 1;
}

}  // namespace replan::experiments
