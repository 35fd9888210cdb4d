// What the catalogue knows of a planner: its name, a summary, its declared parameters and
// how to build it. Each planner family declares its own; the catalogue lists them.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planners/core/planner.h"

namespace replan::planners {

struct ParameterDeclaration {
  std::string name;
  double default_value = 0;
  double min = 0;  // closed range of accepted values
  double max = 0;
  bool integer = false;
  std::string meaning;  // one sentence, with the reason for the default
  // Named values (motion_validation = "certified"): when given, a setting must be one of
  // these names, and the planner receives its index.
  std::vector<std::string> choices = {};
};

struct PlannerDescription {
  std::string name;
  std::string summary;
  std::vector<ParameterDeclaration> parameters;
  std::function<std::unique_ptr<Planner>(PlannerSetup)> make;
  std::string citation = {};  // the paper it follows, when it follows one (`replan describe`)
};

}  // namespace replan::planners
