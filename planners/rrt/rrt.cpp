#include "planners/rrt/rrt.h"

#include "planners/rrt/rrt_parameters.h"

namespace replan::planners {

Rrt::Rrt(PlannerSetup setup, const GoalBiasedParameters& parameters)
    : SingleTreeReplanner(std::move(setup), parameters, parameters.post_process), goal_bias_(parameters.goal_bias) {}

void Rrt::grow(SingleTreeRrt& tree, const PlanningContext& context) {
  tree.extend(goal_biased_sample(context, goal_bias_), context.known);
}

PlannerDescription rrt_description() {
  return {"rrt",
          "LaValle's RRT: one goal-biased tree from the robot, grown by steps; regrown from scratch whenever the path "
          "is blocked",
          goal_biased_parameter_table().declarations(), planner_factory<Rrt>(goal_biased_parameter_table())};
}

}  // namespace replan::planners
