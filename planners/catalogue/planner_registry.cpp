#include "planners/catalogue/planner_registry.h"

#include <algorithm>
#include <stdexcept>

namespace replan::planners {

void PlannerRegistry::add(PlannerDescription planner) {
  const std::string& name = planner.name;
  const auto refuse = [&name](const std::string& problem) {
    throw std::invalid_argument("planner '" + name + "': " + problem);
  };
  if (name.empty()) refuse("a planner needs a name");
  if (std::ranges::any_of(name, [](char c) { return c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '='; })) {
    refuse("a name holds no comma, '=' or white space");
  }
  if (name.starts_with("ompl:")) refuse("ompl: names are OMPL's planners");
  if (!planner.make) refuse("no make function");
  if (std::ranges::any_of(planners_, [&name](const PlannerDescription& added) { return added.name == name; })) {
    refuse("added twice");
  }
  planners_.push_back(std::move(planner));
}

}  // namespace replan::planners
