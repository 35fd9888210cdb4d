#include "experiments/cli/list_planners_command.h"

#include <string>

#include "planners/catalogue/planner_catalogue.h"

namespace replan::experiments {

void list_planners(std::ostream& out) {
  for (const std::string& name : planners::planner_names()) out << name << '\n';
}

}  // namespace replan::experiments
