// `rrt-epn`: RRT-EP/N, the thesis's combination of RRT and EP/N (Barriga 2009, §3.1,
// algorithms 3.1-3.2, and §4.2; EP/N as in epn.h). The thesis's RRT-Connect variant
// (bidirectional_rrt.h), ignoring moving obstacles, finds a first path; it seeds EP/N's
// population with random individuals, and EP/N navigates. When no individual has been
// feasible for `stuck_seconds` (§4.2: two seconds), a new RRT-Connect path from the robot
// joins the population in place of its worst individual, the rest of the population kept.
//
// Where the thesis leaves a choice open:
// - The robot waits while RRT-Connect searches, as no feasible individual is there to
//   follow; a new search is dropped if the population regains a feasible individual
//   first.
// - The new searches ignore moving obstacles too, like the first.
// - The stuck clock starts again when the new individual joins.
// - The RRT-Connect path joins as it is: shortening it is left to EP/N's delete and smooth,
//   which the thesis gives that role.
#pragma once

#include <optional>

#include "planners/core/bidirectional_rrt.h"
#include "planners/core/planner.h"
#include "planners/core/planner_description.h"
#include "planners/epn/epn.h"

namespace replan::planners {

struct RrtEpnParameters : EpnParameters {
  double stuck_seconds = 2;
};

class RrtEvolutionaryPlanner final : public Planner {
 public:
  RrtEvolutionaryPlanner(PlannerSetup setup, const RrtEpnParameters& parameters);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

 private:
  // Runs the RRT-Connect search until it connects (true) or the budget is exhausted.
  bool search(const PlanningContext& context, const Budget& budget);

  PlannerSetup setup_;
  double stuck_seconds_;
  EpnNavigator navigator_;
  std::optional<BidirectionalRrt> search_;
  double last_feasible_ = 0;  // simulated time a feasible individual was last seen
};

PlannerDescription rrt_epn_description();

}  // namespace replan::planners
