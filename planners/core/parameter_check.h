// The checks of planner parameter values against their declarations, shared by
// make_planner (values as numbers) and the scenario reader (values as a file gives them),
// so both refuse the same values with the same words.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planners/core/planner_description.h"

namespace replan::planners {

// The candidate within two edits of `name`, the likely meaning of a typo; nullopt if none is.
std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates);

// "planner 'rrt' has no parameter 'stpe'", with "; did you mean 'step'?" for a likely typo.
std::string unknown_parameter(const PlannerDescription& planner, std::string_view name);

// nullptr if the planner declares no parameter of that name.
const ParameterDeclaration* find_parameter(const PlannerDescription& planner, std::string_view name);

// What is wrong with `value` for the parameter, worded to follow its name ("must lie in
// [1, 1000]"); nullopt if it is accepted. A choice's value is the index of its name.
std::optional<std::string> value_problem(const ParameterDeclaration& declaration, double value);

// "must be one of "certified", "ompl-default"" for a choice parameter.
std::string choices_problem(const ParameterDeclaration& declaration);

// The index of `name` among the parameter's choices; nullopt if it is none of them.
std::optional<double> choice_value(const ParameterDeclaration& declaration, std::string_view name);

// Every declared parameter at its default, then `overrides` over them; throws
// std::invalid_argument naming the planner and parameter for an unknown name or a value
// value_problem() refuses. An override equal to the default is accepted as the default is.
ParameterValues checked_parameters(const PlannerDescription& planner, const ParameterValues& overrides);

}  // namespace replan::planners
