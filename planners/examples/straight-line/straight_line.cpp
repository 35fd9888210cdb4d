// straight-line: the simplest planner a plugin can add, to show how one is written. It
// drives straight at the goal and waits, without searching, while the straight line is
// blocked; in a static map with anything in the way it never arrives.
//
// Provenance: no paper, and not one of the thesis's planners (Barriga 2009); a naive
// baseline written for this example. Departures: none, as it follows no paper; it has no
// parameters to declare.
#include <memory>

#include "planners/catalogue/plugin.h"
#include "planners/core/planner.h"

namespace {

using replan::planners::Budget;
using replan::planners::Path;
using replan::planners::PlanningContext;

class StraightLine final : public replan::planners::Planner {
 public:
  // One collision check a tick: the line from the robot to the goal, against every
  // obstacle the robot knows of. A free line is the path; a blocked one leaves the robot
  // where it is, with a path of its position alone.
  void plan(const PlanningContext& context, const Budget&) override {
    const bool free = context.known.is_free(replan::geometry::Segment{context.robot, context.goal});
    path_ = free ? Path({context.robot, context.goal}) : Path({context.robot});
  }
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<replan::geometry::Segment>&) const override {}  // no tree
};

}  // namespace

extern "C" int replan_plugin_interface_version() { return REPLAN_PLUGIN_INTERFACE_VERSION; }

extern "C" void replan_register_planners(replan::planners::PlannerRegistry& registry) {
  replan::planners::PlannerDescription planner;
  planner.name = "straight-line";
  planner.summary = "drives straight at the goal; waits while the straight line is blocked (a plugin example)";
  planner.make = [](replan::planners::PlannerSetup) { return std::make_unique<StraightLine>(); };
  registry.add(std::move(planner));
}
