#include "planners/multistage/rrt_epn.h"

namespace replan::planners {

RrtEvolutionaryPlanner::RrtEvolutionaryPlanner(PlannerSetup setup, const RrtEpnParameters& parameters)
    : setup_(std::move(setup)),
      stuck_seconds_(parameters.stuck_seconds),
      navigator_(epn_settings(parameters), setup_.random) {}

bool RrtEvolutionaryPlanner::search(const PlanningContext& context, const Budget& budget) {
  if (!search_) {
    search_.emplace(context.robot, context.goal, setup_.nearest_neighbors, setup_.lookups,
                    geometry::ObstacleScope::static_only);
    ++restarts_;
  }
  while (!budget.exhausted()) {
    if (search_->iterate(setup_.random, context.known)) return true;
  }
  return false;
}

void RrtEvolutionaryPlanner::plan(const PlanningContext& context, const Budget& budget) {
  if (!navigator_.seeded()) {
    if (!search(context, budget)) {
      path_ = Path({context.robot});
      return;
    }
    navigator_.seed({search_->path()}, context);
    search_.reset();
    last_feasible_ = context.now;
  } else {
    navigator_.update(context, path_);
    if (navigator_.has_feasible()) {
      last_feasible_ = context.now;
      search_.reset();
    }
    if (search_ || context.now - last_feasible_ >= stuck_seconds_) {
      if (!search(context, budget)) {
        path_ = navigator_.offer(context.robot);
        return;
      }
      navigator_.insert(search_->path(), context);
      search_.reset();
      last_feasible_ = context.now;
    }
  }
  navigator_.evolve(context, budget, setup_.random);
  if (navigator_.has_feasible()) last_feasible_ = context.now;
  path_ = navigator_.offer(context.robot);
}

void RrtEvolutionaryPlanner::append_tree_edges(std::vector<geometry::Segment>& out) const {
  if (search_) search_->append_edges(out);
}

namespace {

const ParameterTable<RrtEpnParameters>& rrt_epn_parameter_table() {
  using Table = ParameterTable<RrtEpnParameters>;
  static const Table table = [] {
    std::vector<Table::Entry> entries = epn_parameter_entries<RrtEpnParameters>();
    entries.push_back(Table::number(
        "stuck_seconds", 0.05, 300, [](auto& s) -> auto& { return s.stuck_seconds; },
        "seconds without a feasible individual before a new RRT-Connect path joins the population: the thesis's "
        "hand-tuned two seconds (section 4.2)"));
    return Table(std::move(entries));
  }();
  return table;
}

}  // namespace

PlannerDescription rrt_epn_description() {
  return {"rrt-epn",
          "RRT-EP/N: an RRT-Connect path ignoring moving obstacles seeds EP/N, which navigates; a new RRT-Connect "
          "path joins the population after two seconds without a feasible individual",
          rrt_epn_parameter_table().declarations(), planner_factory<RrtEvolutionaryPlanner>(rrt_epn_parameter_table())};
}

}  // namespace replan::planners
