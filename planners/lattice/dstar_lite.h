// `dstar-lite`: D* Lite (Koenig & Likhachev, "D* Lite", AAAI 2002; dstar_lite_search.h)
// on an 8-connected lattice over the known world (lattice.h), the standard answer for
// partially known and unknown terrain: the search runs backwards from the goal once, and
// every change of the known world or move of the robot repairs it.
//
// Departures from the paper:
// - The paper's robot moves from vertex to vertex; here it drives the lattice path
//   shortened by the thesis's post-processing (algorithm 3.6, core/post_process.h), so it
//   is off the lattice, joined to it as the lattice's robot anchor.
// - The paper's known world is the robot's map of blocked cells; here it is the known
//   world of replan, moving obstacles included at their current places, every edge
//   certified by the collision checker (so every path offered is free when offered).
// - The paper repairs and then moves within the same step; here a repair may span ticks.
//   While it does, the robot keeps following its last path if that is still free, and
//   waits otherwise; when the lattice knows no path the robot waits.
#pragma once

#include <optional>
#include <vector>

#include "planners/core/planner.h"
#include "planners/core/planner_description.h"
#include "planners/lattice/dstar_lite_search.h"
#include "planners/lattice/lattice.h"

namespace replan::planners {

struct DStarLiteParameters {
  double cell_size = 10;
};

class DStarLite final : public Planner {
 public:
  DStarLite(PlannerSetup setup, const DStarLiteParameters& parameters);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override { return path_.size() > 1; }
  // The lattice path before shortening.
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

 private:
  double cell_size_;
  std::optional<Lattice> lattice_;
  std::optional<DStarLiteSearch> search_;
  geometry::Point goal_;
  std::vector<geometry::Point> lattice_path_;
};

PlannerDescription dstar_lite_description();

}  // namespace replan::planners
