#include "planners/rrt/rrt_connect.h"

namespace replan::planners {

RrtConnect::RrtConnect(PlannerSetup setup) : setup_(std::move(setup)) {}

void RrtConnect::plan(const PlanningContext& context, const Budget& budget) {
  if (!path_.empty()) {
    if (path_.is_free(context.known)) return;
    path_.clear();
  }
  if (!search_) {
    search_.emplace(context.robot, context.goal, setup_.nearest_neighbors, setup_.lookups);
    ++restarts_;
  }
  while (!budget.exhausted()) {
    if (!search_->iterate(setup_.random, context.known)) continue;
    // The trees may have grown over several ticks while obstacles moved: the path is
    // checked against what is known now before the robot may follow it.
    Path found(search_->path());
    search_.reset();
    if (found.is_free(context.known)) path_ = std::move(found);
    return;
  }
}

void RrtConnect::append_tree_edges(std::vector<geometry::Segment>& out) const {
  if (search_) search_->append_edges(out);
}

PlannerDescription rrt_connect_description() {
  return {"rrt-connect",
          "the thesis's RRT-Connect; replans from scratch whenever the path is blocked",
          {},
          [](PlannerSetup setup) { return std::make_unique<RrtConnect>(std::move(setup)); }};
}

}  // namespace replan::planners
