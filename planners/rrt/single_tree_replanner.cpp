#include "planners/rrt/single_tree_replanner.h"

#include "planners/core/post_process.h"
#include "planners/core/sampling.h"

namespace replan::planners {

SingleTreeReplanner::SingleTreeReplanner(PlannerSetup setup, const SingleTreeParameters& parameters, bool post_process)
    : setup_(std::move(setup)),
      step_(parameters.step),
      blocked_(parameters.midpoint_rule ? BlockedExtension::midpoint : BlockedExtension::trapped),
      post_process_(post_process) {}

void SingleTreeReplanner::plan(const PlanningContext& context, const Budget& budget) {
  if (!path_.empty()) {
    if (path_.is_free(context.known)) return;
    path_.clear();
  }
  if (!search_) {
    search_.emplace(context.robot, context.goal, step_, blocked_, setup_.nearest_neighbors, setup_.lookups);
    ++restarts_;
    // A tree heads for the goal first, so that a free straight motion to it within a step
    // is found at once, as the project's bidirectional search does.
    heading_for_goal_ = true;
  }
  while (!budget.exhausted()) {
    if (heading_for_goal_) {
      search_->extend(context.goal, context.known);
      heading_for_goal_ = false;
    } else {
      grow(*search_, context);
    }
    if (!search_->reached_goal()) continue;
    Path found(search_->path());
    search_.reset();
    plan_found(found);
    // The tree may have grown over several ticks while obstacles moved: the path is
    // checked against what is known now before the robot may follow it.
    if (!found.is_free(context.known)) return;
    path_ = post_process_ ? post_process(found, context.known) : std::move(found);
    return;
  }
}

void SingleTreeReplanner::append_tree_edges(std::vector<geometry::Segment>& out) const {
  if (search_) search_->tree().append_edges(out);
}

geometry::Point SingleTreeReplanner::goal_biased_sample(const PlanningContext& context, double goal_bias) {
  if (setup_.random.chance(goal_bias)) return context.goal;
  return sample_uniform(context.known, setup_.random);
}

}  // namespace replan::planners
