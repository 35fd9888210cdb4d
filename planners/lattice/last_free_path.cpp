#include "planners/lattice/last_free_path.h"

namespace replan::planners {

Path last_free_path(const Path& last, const PlanningContext& context) {
  if (last.empty() || last.front() != context.robot || !last.is_free(context.known)) return Path({context.robot});
  return last;
}

}  // namespace replan::planners
