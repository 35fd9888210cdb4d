// RRT-Connect (Kuffner & LaValle 2000) as the thesis runs it (§4.2), and the baseline of
// every dynamic comparison: keep the path while it is free; when it is blocked, throw
// everything away and search again from scratch (the "iterated RRT" of Zucker et al. 2007).
// The robot waits while it searches.
// Departure from the paper, following the thesis: instead of CONNECT's repeated steps, each
// iteration extends both trees once towards the same random sample with the midpoint rule
// of extend.h, and the trees are joined when both reach it (bidirectional_rrt.h).
#pragma once

#include <optional>

#include "planners/core/bidirectional_rrt.h"
#include "planners/core/planner.h"
#include "planners/core/planner_description.h"

namespace replan::planners {

class RrtConnect final : public Planner {
 public:
  explicit RrtConnect(PlannerSetup setup);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

 private:
  PlannerSetup setup_;
  std::optional<BidirectionalRrt> search_;
};

PlannerDescription rrt_connect_description();

}  // namespace replan::planners
