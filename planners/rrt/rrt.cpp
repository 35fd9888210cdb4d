#include "planners/rrt/rrt.h"

#include "planners/rrt/rrt_parameters.h"

namespace replan::planners {

Rrt::Rrt(PlannerSetup setup)
    : SingleTreeReplanner(setup, setup.parameters.at("post_process") != 0),
      goal_bias_(setup.parameters.at("goal_bias")) {}

void Rrt::grow(SingleTreeRrt& tree, const PlanningContext& context) {
  tree.extend(goal_biased_sample(context, goal_bias_), context.known);
}

PlannerDescription rrt_description() {
  return {"rrt",
          "LaValle's RRT: one goal-biased tree from the robot, grown by steps; regrown from scratch whenever the path "
          "is blocked",
          {goal_bias_parameter(), step_parameter(), midpoint_rule_parameter(), post_process_parameter()},
          [](PlannerSetup setup) { return std::make_unique<Rrt>(std::move(setup)); }};
}

}  // namespace replan::planners
