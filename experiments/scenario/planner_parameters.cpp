#include "experiments/scenario/planner_parameters.h"

#include "experiments/scenario/scenario_error.h"
#include "planners/core/parameter_check.h"

namespace replan::experiments {
namespace {

// The setting as a number: a choice's index, a boolean's 0 or 1; checked as make_planner
// checks its overrides (planners/core/parameter_check.h).
double numeric_value(const Scenario& scenario, const std::string& name, const ParameterSetting& setting,
                     const planners::ParameterDeclaration& declaration) {
  const auto fail = [&](const std::string& problem) {
    throw ScenarioError(scenario.source.string(), setting.line, "parameter '" + name + "' " + problem);
  };
  if (!declaration.choices.empty()) {
    const auto* text = std::get_if<std::string>(&setting.value);
    const auto chosen = text ? planners::choice_value(declaration, *text) : std::nullopt;
    if (!chosen) fail(planners::choices_problem(declaration));
    return *chosen;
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
  if (const auto problem = planners::value_problem(declaration, value)) fail(*problem);
  return value;
}

}  // namespace

planners::ParameterValues resolve_planner_parameters(const Scenario& scenario,
                                                     const planners::PlannerDescription& planner) {
  planners::ParameterValues values = planners::checked_parameters(planner, {});
  const auto settings = scenario.planner_parameters.find(planner.name);
  if (settings == scenario.planner_parameters.end()) return values;
  for (const auto& [name, setting] : settings->second) {
    const planners::ParameterDeclaration* declaration = planners::find_parameter(planner, name);
    if (!declaration) {
      throw ScenarioError(scenario.source.string(), setting.line, planners::unknown_parameter(planner, name));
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
    const auto meant = planners::closest_name(name, planners::planner_names());
    throw ScenarioError(scenario.source.string(), line,
                        "[planners." + name + "] names no planner" + (meant ? "; did you mean '" + *meant + "'?" : "") +
                            "; registered:" + known);
  }
}

}  // namespace replan::experiments
