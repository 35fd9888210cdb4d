// What a plugin hands its planners to (see plugin.h): a list of descriptions that refuses
// a name given twice. The plugin loader moves them beside the catalogue's.
#pragma once

#include <vector>

#include "planners/core/planner_description.h"

namespace replan::planners {

class PlannerRegistry {
 public:
  // Throws std::invalid_argument for an empty name, one with a comma or white space (the
  // command line writes NAME,key=value), an ompl: name, a name added before, or no make.
  void add(PlannerDescription planner);

  std::vector<PlannerDescription>& planners() { return planners_; }

 private:
  std::vector<PlannerDescription> planners_;
};

}  // namespace replan::planners
