#include "planners/lattice/dstar_lite.h"

#include <memory>

#include "planners/core/parameter_table.h"
#include "planners/core/post_process.h"
#include "planners/lattice/cell_size_parameter.h"
#include "planners/lattice/last_free_path.h"

namespace replan::planners {
namespace {

const ParameterTable<DStarLiteParameters>& dstar_lite_parameter_table() {
  static const ParameterTable<DStarLiteParameters> table({cell_size_parameter<DStarLiteParameters>()});
  return table;
}

}  // namespace

DStarLite::DStarLite(PlannerSetup, const DStarLiteParameters& parameters) : cell_size_(parameters.cell_size) {}

void DStarLite::plan(const PlanningContext& context, const Budget& budget) {
  if (!search_ || context.goal != goal_) {
    search_.reset();
    lattice_.emplace(context.known.map_bounds(), cell_size_, geometry::ObstacleScope::static_and_moving, context.robot,
                     context.goal);
    search_.emplace(*lattice_);
    goal_ = context.goal;
    path_.clear();
    ++restarts_;
  }
  search_->apply(context.changes, context.known.robot_half_size());
  search_->move_robot(context.robot);
  if (search_->compute(context.known, budget)) {
    lattice_path_.clear();
    if (search_->cost_to_goal() != Lattice::unreachable) {
      for (const Lattice::Vertex v : search_->path(context.known)) lattice_path_.push_back(lattice_->point(v));
    }
    path_ = lattice_path_.empty() ? Path({context.robot}) : post_process(Path(lattice_path_), context.known);
    return;
  }
  // Still repairing: the last path, if it is still free from where the robot is.
  path_ = last_free_path(path_, context);
}

void DStarLite::append_tree_edges(std::vector<geometry::Segment>& out) const {
  for (std::size_t i = 1; i < lattice_path_.size(); ++i) out.push_back({lattice_path_[i - 1], lattice_path_[i]});
}

PlannerDescription dstar_lite_description() {
  return {"dstar-lite",
          "D* Lite (Koenig & Likhachev 2002) on an 8-connected lattice over the known world, repaired as it changes, "
          "its path shortened by the thesis's post-processing",
          dstar_lite_parameter_table().declarations(), planner_factory<DStarLite>(dstar_lite_parameter_table()),
          "S. Koenig and M. Likhachev, \"D* Lite\", Proc. AAAI 2002, pp. 476-483"};
}

}  // namespace replan::planners
