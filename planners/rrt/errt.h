// `errt`: the Execution Extended RRT, after J. Bruce and M. Veloso, "Real-time randomized
// path planning for robot navigation", IROS 2002, vol. 3, pp. 2383-2388 [BV02] (thesis
// §2.3, algorithm ChooseTarget).
//
// One tree rooted at the robot, extended by steps of at most `step`. Each target is the
// goal with probability goal_probability, a waypoint drawn from the waypoint cache with
// probability waypoint_probability, else uniform over the map. Every plan found puts its
// states into the cache (random replacement once full), so a tree grown after the path
// is blocked is drawn along the old plan, most of which still holds.
//
// Where this follows the thesis rather than the paper, or decides what neither says:
// - A blocked extension adds nothing, as in the paper; midpoint_rule = 1 gives the
//   thesis's EXTEND (§4.2, point 2), which adds the midpoint to the first contact.
// - The path is kept while it is free; when it is blocked ("when the tree is no longer
//   valid", thesis §2.3) a new tree is grown from the robot, which waits meanwhile. The
//   first target of each tree is the goal.
// - The paper's cache size is not in the thesis: cache_capacity holds one whole plan.
// - While the cache is empty the waypoint share goes to uniform targets.
// - Every found plan enters the cache, also one that moving obstacles block before the
//   robot can follow it: its states still lead round the static obstacles.
// - The paper's adaptive cost penalty search is left out: the thesis notes that the paper
//   gives neither its details nor results.
#pragma once

#include "planners/core/planner_description.h"
#include "planners/core/waypoint_cache.h"
#include "planners/rrt/single_tree_replanner.h"

namespace replan::planners {

struct ErrtParameters : SingleTreeParameters {
  double goal_probability = 0.1;
  double waypoint_probability = 0.6;
  std::size_t cache_capacity = 50;
};

class Errt final : public SingleTreeReplanner {
 public:
  Errt(PlannerSetup setup, const ErrtParameters& parameters);

  const WaypointCache& waypoint_cache() const { return cache_; }

 private:
  void grow(SingleTreeRrt& tree, const PlanningContext& context) override;
  // The thesis's ChooseTarget.
  geometry::Point choose_target(const PlanningContext& context);
  void plan_found(const Path& plan) override;

  double goal_probability_;
  double waypoint_probability_;
  WaypointCache cache_;
};

PlannerDescription errt_description();

}  // namespace replan::planners
