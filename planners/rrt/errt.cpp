#include "planners/rrt/errt.h"

#include "planners/core/sampling.h"
#include "planners/rrt/rrt_parameters.h"

namespace replan::planners {

Errt::Errt(PlannerSetup setup, const ErrtParameters& parameters)
    : SingleTreeReplanner(std::move(setup), parameters, false),
      goal_probability_(parameters.goal_probability),
      waypoint_probability_(parameters.waypoint_probability),
      cache_(parameters.cache_capacity) {}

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

namespace {

const ParameterTable<ErrtParameters>& errt_parameter_table() {
  using Table = ParameterTable<ErrtParameters>;
  static const Table table({
      Table::number(
          "goal_probability", 0, 1, [](auto& s) -> auto& { return s.goal_probability; },
          "probability that a target is the goal; 0.1, the value of Bruce and Veloso's paper (thesis §2.3)"),
      Table::number(
          "waypoint_probability", 0, 1, [](auto& s) -> auto& { return s.waypoint_probability; },
          "probability that a target is a waypoint from the cache; 0.6, the value of Bruce and Veloso's paper "
          "(thesis §2.3); goal_probability + waypoint_probability above 1 leaves no uniform targets"),
      Table::integer(
          "cache_capacity", 0, 10000, [](auto& s) -> auto& { return s.cache_capacity; },
          "how many states the waypoint cache holds; the thesis gives no value from the paper, and 50 holds a whole "
          "plan of either thesis map at the default step (some 45 states)"),
      step_parameter<ErrtParameters>(),
      midpoint_rule_parameter<ErrtParameters>(),
  });
  return table;
}

}  // namespace

PlannerDescription errt_description() {
  return {"errt",
          "Bruce and Veloso's execution extended RRT: one tree from the robot whose targets are the goal, waypoints "
          "of earlier plans or uniform samples; regrown when the path is blocked",
          errt_parameter_table().declarations(), planner_factory<Errt>(errt_parameter_table())};
}

}  // namespace replan::planners
