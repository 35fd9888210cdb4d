// `replan list-planners`: the registered planner names, one a line.
#pragma once

#include <ostream>

namespace replan::experiments {

void list_planners(std::ostream& out);

}  // namespace replan::experiments
