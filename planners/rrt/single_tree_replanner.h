// The closed-loop behaviour that rrt, rrrt and errt share, that of the iterated baseline:
// keep the path while it is free; when it is blocked, drop it and grow a new single tree
// from the robot (single_tree_rrt.h), the robot waiting until the tree reaches the goal.
// The planners differ in how they grow the tree, and in what they keep from a found plan.
#pragma once

#include <optional>

#include "planners/core/planner.h"
#include "planners/rrt/rrt_parameters.h"
#include "planners/rrt/single_tree_rrt.h"

namespace replan::planners {

class SingleTreeReplanner : public Planner {
 public:
  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

 protected:
  // `post_process`: shortcut each found path with the thesis's postProcess.
  SingleTreeReplanner(PlannerSetup setup, const SingleTreeParameters& parameters, bool post_process);

  // One iteration of the search on the current tree (after its first, which extends it
  // towards the goal).
  virtual void grow(SingleTreeRrt& tree, const PlanningContext& context) = 0;
  // Every plan a tree finds, before it is checked against what moved meanwhile.
  virtual void plan_found(const Path&) {}

  // The goal with probability `goal_bias`, else uniform over the free bounds.
  geometry::Point goal_biased_sample(const PlanningContext& context, double goal_bias);
  Random& random() { return setup_.random; }

 private:
  PlannerSetup setup_;
  double step_;
  BlockedExtension blocked_;
  bool post_process_;
  std::optional<SingleTreeRrt> search_;
  bool heading_for_goal_ = false;
};

}  // namespace replan::planners
