#include "planners/core/parameter_check.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "geometry/base/number_text.h"

namespace replan::planners {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  constexpr std::size_t typo_distance = 2;
  std::optional<std::string> closest;
  std::size_t closest_distance = typo_distance + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = edit_distance(name, candidate);
    if (distance < closest_distance) {
      closest = candidate;
      closest_distance = distance;
    }
  }
  return closest;
}

std::string unknown_parameter(const PlannerDescription& planner, std::string_view name) {
  std::vector<std::string> names;
  for (const ParameterDeclaration& declaration : planner.parameters) names.push_back(declaration.name);
  std::string problem = "planner '" + planner.name + "' has no parameter '" + std::string(name) + "'";
  if (const auto meant = closest_name(name, names)) problem += "; did you mean '" + *meant + "'?";
  return problem;
}

const ParameterDeclaration* find_parameter(const PlannerDescription& planner, std::string_view name) {
  const auto found = std::ranges::find(planner.parameters, name, &ParameterDeclaration::name);
  return found == planner.parameters.end() ? nullptr : &*found;
}

std::string choices_problem(const ParameterDeclaration& declaration) {
  std::string names;
  for (const std::string& choice : declaration.choices) names += (names.empty() ? "\"" : ", \"") + choice + '"';
  return "must be one of " + names;
}

std::optional<double> choice_value(const ParameterDeclaration& declaration, std::string_view name) {
  const auto chosen = std::ranges::find(declaration.choices, name);
  if (chosen == declaration.choices.end()) return std::nullopt;
  return static_cast<double>(chosen - declaration.choices.begin());
}

std::optional<std::string> value_problem(const ParameterDeclaration& declaration, double value) {
  const bool integer = std::isfinite(value) && value == std::trunc(value);
  if (!declaration.choices.empty()) {
    const bool index = integer && value >= 0 && value < static_cast<double>(declaration.choices.size());
    if (!index) return choices_problem(declaration);
    return std::nullopt;
  }
  if (declaration.integer && std::isfinite(value) && !integer) return "must be an integer";
  if (!std::isfinite(value) || value < declaration.min || value > declaration.max) {
    return "must lie in [" + number_text(declaration.min) + ", " + number_text(declaration.max) + "]";
  }
  return std::nullopt;
}

ParameterValues checked_parameters(const PlannerDescription& planner, const ParameterValues& overrides) {
  ParameterValues values;
  for (const ParameterDeclaration& declaration : planner.parameters) {
    values[declaration.name] = declaration.default_value;
  }
  for (const auto& [name, value] : overrides) {
    const ParameterDeclaration* declaration = find_parameter(planner, name);
    if (!declaration) throw std::invalid_argument(unknown_parameter(planner, name));
    // A default is accepted as declared: OMPL's lie outside its own suggested ranges at times.
    if (value == declaration->default_value) continue;
    if (const auto problem = value_problem(*declaration, value)) {
      throw std::invalid_argument("planner '" + planner.name + "': parameter '" + name + "' " + *problem);
    }
    values[name] = value;
  }
  return values;
}

}  // namespace replan::planners
