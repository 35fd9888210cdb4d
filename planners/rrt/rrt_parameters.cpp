#include "planners/rrt/rrt_parameters.h"

namespace replan::planners {

const ParameterTable<GoalBiasedParameters>& goal_biased_parameter_table() {
  using Settings = GoalBiasedParameters;
  static const ParameterTable<Settings> table({goal_bias_parameter<Settings>(), step_parameter<Settings>(),
                                               midpoint_rule_parameter<Settings>(),
                                               post_process_parameter<Settings>()});
  return table;
}

}  // namespace replan::planners
