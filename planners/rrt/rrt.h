// `rrt`: LaValle's Rapidly-Exploring Random Tree, after S. M. LaValle, "Rapidly-Exploring
// Random Trees: A new tool for path planning", tech. report, Iowa State University, 1998
// [Lav98] (thesis §2.1, algorithms BuildRRT and Extend).
//
// One tree rooted at the robot; each target is the goal with probability goal_bias, else
// uniform over the map; EXTEND moves at most `step` towards it; the tree stops growing
// when a node within a step of the goal reaches it by a free motion.
//
// Where this follows the thesis rather than the paper, or decides what neither says:
// - A blocked extension adds nothing ("trapped"), as in the paper and thesis §2.1;
//   midpoint_rule = 1 gives the thesis's EXTEND of §4.2 (point 2), which adds the
//   midpoint to the first contact: made for its two-tree variants, in one tree it piles
//   nodes against obstacles and costs more work (see the parameter).
// - One tree, as in the paper and thesis §2.1, not the two trees that §4.2 gives every
//   RRT variant of the thesis's experiments: this planner is the plain baseline.
// - In a changing world (the paper plans once): the path is kept while it is free and a
//   new tree is grown from the robot when it is blocked, the robot waiting meanwhile, as
//   the iterated baseline does; the first target of each tree is the goal.
// - post_process shortcuts each path with the thesis's postProcess (algorithm 3.6); off
//   by default, as the paper has no post-processing.
#pragma once

#include "planners/core/planner_description.h"
#include "planners/rrt/single_tree_replanner.h"

namespace replan::planners {

class Rrt final : public SingleTreeReplanner {
 public:
  Rrt(PlannerSetup setup, const GoalBiasedParameters& parameters);

 private:
  void grow(SingleTreeRrt& tree, const PlanningContext& context) override;

  double goal_bias_;
};

PlannerDescription rrt_description();

}  // namespace replan::planners
