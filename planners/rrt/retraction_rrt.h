// `rrrt`: the Retraction-based RRT, after L. Zhang and D. Manocha, "An efficient
// retraction-based RRT planner", ICRA 2008, pp. 3743-3750 [ZM08] (thesis §2.2,
// algorithm "Retraction-based RRT Extension").
//
// As `rrt` (rrt.h), except when an extension's motion meets an obstacle: instead of
// stopping there, the tree is extended in turn towards the points of the retraction
// (retraction.h), from the contact round the obstacle's boundary to its point closest to
// the sample. A sample in collision is thus retracted to its obstacle's nearest boundary
// point, and the tree slides along obstacles, round their corners, into the narrow
// passages between them.
//
// Where this follows the thesis rather than the paper, or decides what neither says:
// - The paper's optimisation-based retraction reduces, for our axis-aligned inflated
//   boxes, to an exact construction (retraction.h); its set S is the corners passed and
//   the closest boundary point.
// - Retraction is tried whenever the motion is blocked, as in the thesis's algorithm
//   (Optimize(q_r, q_n) after CollisionFree(q_n, q_r) fails), not only for samples in
//   collision: for a free sample behind an obstacle the closest boundary point is the
//   obstacle's side facing it. A motion that leaves the map, or whose retraction would,
//   is settled as in `rrt` (trapped, or the midpoint under midpoint_rule).
// - The obstacle retracted from is the box the motion met first; where inflated boxes
//   overlap, points of S inside a neighbour are left to the extension towards them, whose
//   own check blocks it, so each point costs no separate check.
// - One tree, extensions of at most `step` (also towards the points of S), goal bias, the
//   first target at the goal, and the replanning of `rrt` in a changing world: see rrt.h.
#pragma once

#include "planners/core/planner_description.h"
#include "planners/rrt/single_tree_replanner.h"

namespace replan::planners {

class RetractionRrt final : public SingleTreeReplanner {
 public:
  RetractionRrt(PlannerSetup setup, const GoalBiasedParameters& parameters);

 private:
  void grow(SingleTreeRrt& tree, const PlanningContext& context) override;

  double goal_bias_;
};

PlannerDescription retraction_rrt_description();

}  // namespace replan::planners
