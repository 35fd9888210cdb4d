// straight-line: a planner of one's own, written outside replan's tree, to show how a
// plugin is made from replan's pieces. It drives straight at the goal while that line is
// free; when it is blocked it searches around with the bidirectional RRT of
// planners/core (the thesis's RRT-Connect variant, §4.2) and, if `shortcut` is on, shortens
// the path found with the thesis's post-processing (algorithm 3.6).
//
// Provenance: not one of the thesis's planners (Barriga 2009); a baseline written for this
// example. Departures: none, as it follows no paper.
#include <memory>
#include <optional>

#include "planners/catalogue/plugin.h"
#include "planners/core/bidirectional_rrt.h"
#include "planners/core/parameter_table.h"
#include "planners/core/planner.h"
#include "planners/core/post_process.h"

namespace {

using replan::planners::BidirectionalRrt;
using replan::planners::Budget;
using replan::planners::ParameterTable;
using replan::planners::Path;
using replan::planners::PlannerSetup;
using replan::planners::PlanningContext;

struct StraightLineParameters {
  bool shortcut = true;
};

const ParameterTable<StraightLineParameters>& parameter_table() {
  using Table = ParameterTable<StraightLineParameters>;
  static const Table table({Table::flag(
      "shortcut", [](auto& p) -> auto& { return p.shortcut; },
      "Shorten a path found by search with the thesis's greedy post-processing: on by default, as the detour "
      "an RRT finds is otherwise driven corner by corner.")});
  return table;
}

class StraightLine final : public replan::planners::Planner {
 public:
  StraightLine(PlannerSetup setup, const StraightLineParameters& parameters)
      : setup_(std::move(setup)), parameters_(parameters) {}

  void plan(const PlanningContext& context, const Budget& budget) override {
    if (path_.size() > 1 && path_.is_free(context.known)) return;
    // One counted check: the straight line from the robot to the goal.
    if (context.known.is_free(replan::geometry::Segment{context.robot, context.goal})) {
      path_ = Path({context.robot, context.goal});
      search_.reset();
      return;
    }
    path_ = Path({context.robot});
    if (!search_) {
      search_.emplace(context.robot, context.goal, setup_.nearest_neighbors, setup_.lookups);
      ++restarts_;
    }
    while (!budget.exhausted()) {
      if (!search_->iterate(setup_.random, context.known)) continue;
      Path found(search_->path());
      search_.reset();
      if (!found.is_free(context.known)) return;
      path_ = parameters_.shortcut ? replan::planners::post_process(found, context.known) : std::move(found);
      return;
    }
  }
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<replan::geometry::Segment>& out) const override {
    if (search_) search_->append_edges(out);
  }

 private:
  PlannerSetup setup_;
  StraightLineParameters parameters_;
  std::optional<BidirectionalRrt> search_;
};

}  // namespace

extern "C" int replan_plugin_interface_version() { return REPLAN_PLUGIN_INTERFACE_VERSION; }

extern "C" void replan_register_planners(replan::planners::PlannerRegistry& registry) {
  replan::planners::PlannerDescription planner;
  planner.name = "straight-line";
  planner.summary = "drives straight at the goal while the line is free, else searches around it (a plugin example)";
  planner.parameters = parameter_table().declarations();
  planner.make = replan::planners::planner_factory<StraightLine>(parameter_table());
  registry.add(std::move(planner));
}
