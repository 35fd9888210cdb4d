#include "experiments/scenario/planner_parameters.h"

#include <algorithm>
#include <cmath>

#include "experiments/scenario/scenario_error.h"
#include "geometry/base/number_text.h"

namespace replan::experiments {
namespace {

double numeric_value(const Scenario& scenario, const std::string& name, const ParameterSetting& setting,
                     const planners::ParameterDeclaration& declaration) {
  const auto fail = [&](const std::string& problem) {
    throw ScenarioError(scenario.source.string(), setting.line, "parameter '" + name + "' " + problem);
  };
  if (!declaration.choices.empty()) {
    const auto* text = std::get_if<std::string>(&setting.value);
    const auto chosen = text ? std::ranges::find(declaration.choices, *text) : declaration.choices.end();
    if (chosen == declaration.choices.end()) {
      std::string names;
      for (const std::string& choice : declaration.choices) names += (names.empty() ? "\"" : ", \"") + choice + '"';
      fail("must be one of " + names);
    }
    return static_cast<double>(chosen - declaration.choices.begin());
  }
  double value = 0;
  if (const auto* integer = std::get_if<std::int64_t>(&setting.value)) {
    value = static_cast<double>(*integer);
  } else if (const auto* real = std::get_if<double>(&setting.value)) {
    if (declaration.integer) fail("must be an integer");
    value = *real;
  } else if (const auto* flag = std::get_if<bool>(&setting.value)) {
    value = *flag ? 1 : 0;
  } else {
    fail("must be a number");
  }
  if (!std::isfinite(value) || value < declaration.min || value > declaration.max) {
    fail("must lie in [" + number_text(declaration.min) + ", " + number_text(declaration.max) + "]");
  }
  return value;
}

}  // namespace

planners::ParameterValues resolve_planner_parameters(const Scenario& scenario,
                                                     const planners::PlannerDescription& planner) {
  planners::ParameterValues values;
  for (const auto& declaration : planner.parameters) values[declaration.name] = declaration.default_value;
  const auto settings = scenario.planner_parameters.find(planner.name);
  if (settings == scenario.planner_parameters.end()) return values;
  for (const auto& [name, setting] : settings->second) {
    // An init-capture: clang 14 (the fuzz build) cannot capture a structured binding.
    const auto declaration = std::find_if(planner.parameters.begin(), planner.parameters.end(),
                                          [&wanted = name](const auto& candidate) { return candidate.name == wanted; });
    if (declaration == planner.parameters.end()) {
      throw ScenarioError(scenario.source.string(), setting.line,
                          "planner '" + planner.name + "' has no parameter '" + name + "'");
    }
    values[name] = numeric_value(scenario, name, setting, *declaration);
  }
  return values;
}

void check_planner_names(const Scenario& scenario) {
  for (const auto& [name, settings] : scenario.planner_parameters) {
    const std::size_t line = settings.empty() ? 0 : settings.begin()->second.line;
    try {
      if (planners::find_planner(name)) continue;
    } catch (const std::invalid_argument& unavailable) {  // an ompl: name OMPL does not offer here
      throw ScenarioError(scenario.source.string(), line, "[planners." + name + "]: " + unavailable.what());
    }
    std::string known;
    for (const auto& planner : planners::planner_catalogue()) known += " " + planner.name;
    throw ScenarioError(scenario.source.string(), line,
                        "[planners." + name + "] names no planner; registered:" + known);
  }
}

}  // namespace replan::experiments
