#include "planners/rrt/errt.h"

#include "planners/core/sampling.h"
#include "planners/rrt/rrt_parameters.h"

namespace replan::planners {

Errt::Errt(PlannerSetup setup)
    : SingleTreeReplanner(setup, false),
      goal_probability_(setup.parameters.at("goal_probability")),
      waypoint_probability_(setup.parameters.at("waypoint_probability")),
      cache_(static_cast<std::size_t>(setup.parameters.at("cache_capacity"))) {}

void Errt::grow(SingleTreeRrt& tree, const PlanningContext& context) {
  tree.extend(choose_target(context), context.known);
}

geometry::Point Errt::choose_target(const PlanningContext& context) {
  const double p = random().uniform01();
  if (p < goal_probability_) return context.goal;
  if (p < goal_probability_ + waypoint_probability_) {
    if (const auto waypoint = cache_.sample(random())) return *waypoint;
  }
  return sample_uniform(context.known, random());
}

void Errt::plan_found(const Path& plan) { cache_.add_plan(plan.waypoints(), random()); }

PlannerDescription errt_description() {
  return {"errt",
          "Bruce and Veloso's execution extended RRT: one tree from the robot whose targets are the goal, waypoints "
          "of earlier plans or uniform samples; regrown when the path is blocked",
          {{"goal_probability", 0.1, 0, 1, false,
            "probability that a target is the goal; 0.1, the value of Bruce and Veloso's paper (thesis §2.3)"},
           {"waypoint_probability", 0.6, 0, 1, false,
            "probability that a target is a waypoint from the cache; 0.6, the value of Bruce and Veloso's paper "
            "(thesis §2.3); goal_probability + waypoint_probability above 1 leaves no uniform targets"},
           {"cache_capacity", 50, 0, 10000, true,
            "how many states the waypoint cache holds; the thesis gives no value from the paper, and 50 holds a whole "
            "plan of either thesis map at the default step (some 45 states)"},
           step_parameter(),
           midpoint_rule_parameter()},
          [](PlannerSetup setup) { return std::make_unique<Errt>(std::move(setup)); }};
}

}  // namespace replan::planners
