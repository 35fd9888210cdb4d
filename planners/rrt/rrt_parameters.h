// The parameters that the single-tree RRT planners (rrt, rrrt, errt) share, as struct
// fields and table entries, so that each means the same, with the same default, in all of
// them. The entries are templates over the planner's parameter struct, which derives from
// these.
#pragma once

#include "planners/core/parameter_table.h"

namespace replan::planners {

// What every single-tree replanner reads (single_tree_replanner.h).
struct SingleTreeParameters {
  double step = 30;
  bool midpoint_rule = false;
};

// rrt's and rrrt's.
struct GoalBiasedParameters : SingleTreeParameters {
  double goal_bias = 0.05;
  bool post_process = false;
};

template <typename Settings>
typename ParameterTable<Settings>::Entry goal_bias_parameter() {
  return ParameterTable<Settings>::number(
      "goal_bias", 0, 1, [](auto& s) -> auto& { return s.goal_bias; },
      "probability that a target is the goal rather than a uniform sample; 0.05, the usual value (OMPL's RRT "
      "default too), pulls the tree to the goal while nineteen targets in twenty still explore");
}

template <typename Settings>
typename ParameterTable<Settings>::Entry step_parameter() {
  return ParameterTable<Settings>::number(
      "step", 1, 1000, [](auto& s) -> auto& { return s.step; },
      "longest extension, in map units; 30, three robot widths and about the width of map 1's doors (25 to 50 "
      "units), explores at the scale of the passages to be found, and from 10 to 30 the work of a first plan "
      "falls by a quarter on map 1 and by half on map 2");
}

template <typename Settings>
typename ParameterTable<Settings>::Entry midpoint_rule_parameter() {
  return ParameterTable<Settings>::flag(
      "midpoint_rule", [](auto& s) -> auto& { return s.midpoint_rule; },
      "1 makes a blocked extension add the midpoint between its node and the first contact, the thesis's "
      "EXTEND (§4.2, point 2); 0 by default, the paper's Extend, which adds nothing: in a single tree the "
      "midpoints pile up against obstacles, and a first plan of map 1 (map 2) costs 1.7 (2.4) times the work");
}

template <typename Settings>
typename ParameterTable<Settings>::Entry post_process_parameter() {
  return ParameterTable<Settings>::flag(
      "post_process", [](auto& s) -> auto& { return s.post_process; },
      "1 shortcuts every found path with the thesis's postProcess (algorithm 3.6); 0 by default, to stay "
      "faithful to the paper, which has no post-processing");
}

// rrt's and rrrt's table: goal_bias, step, midpoint_rule, post_process.
const ParameterTable<GoalBiasedParameters>& goal_biased_parameter_table();

}  // namespace replan::planners
