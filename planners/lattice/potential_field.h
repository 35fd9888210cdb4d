// `potential-field`: a potential-field navigator, the thesis's own suggestion for future
// work (§5.1), built so that it has no local minima on the static map: the attractive
// potential is the wavefront navigation function of the known static world (wavefront.h;
// Barraquand & Latombe 1991), and the robot follows its steepest descent over the lattice,
// the path shortened by the thesis's post-processing (algorithm 3.6).
//
// Moving obstacles add Khatib's repulsive potential ("Real-time obstacle avoidance for
// manipulators and mobile robots", IJRR 1986): U = k * rho0 * (rho0 / rho - 1)^2 within
// the influence distance rho0 of an obstacle's inflated box, rho the distance to it,
// infinite on it, k the parameter `repulsion` (Khatib's 1/2 eta (1/rho - 1/rho0)^2 with
// eta = 2 k rho0^3, so that U is in map units like the wave's potential), summed over the
// obstacles. Chosen over replanning the wavefront each tick:
// the moving obstacles change every tick, and a wave redone over the whole map each tick
// would be dstar-lite's answer recomputed from scratch, while the static wave is redone
// only when a hidden obstacle appears (cheaply: the lattice keeps its certified edges).
// The price is Khatib's: near moving obstacles the sum may have local minima, where the
// robot waits for them to move on.
//
// Decided here, as neither paper says:
// - The descent is over lattice edges certified against the static world; the descended
//   path, once shortened (against static and moving obstacles), is cut before its first
//   segment a moving obstacle blocks, so the robot stops short of it. Only the part
//   beyond every moving obstacle's influence is shortened: a shortcut would undo the
//   detour the repulsion made.
// - The repulsion reads the known moving obstacles' boxes from the collision checker
//   (uncounted, as DRRT reads the changed boxes); every freedom answer is a counted check.
// - While the wave is still spreading (the first ticks, and after an obstacle appears)
//   the robot keeps its last path if that is still free, and waits otherwise.
#pragma once

#include <optional>
#include <vector>

#include "planners/core/planner.h"
#include "planners/core/planner_description.h"
#include "planners/lattice/lattice.h"
#include "planners/lattice/wavefront.h"

namespace replan::planners {

struct PotentialFieldParameters {
  double cell_size = 10;
  double influence_distance = 30;
  double repulsion = 1;
};

class PotentialField final : public Planner {
 public:
  PotentialField(PlannerSetup setup, const PotentialFieldParameters& parameters);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override { return path_.size() > 1; }
  // The descended lattice path before shortening.
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

 private:
  double repulsion_at(geometry::Point p, const geometry::CollisionChecker& known) const;
  // The steepest descent of the summed potential from the robot, to the goal or to a
  // local minimum.
  std::vector<geometry::Point> descend(const geometry::CollisionChecker& known);
  // The descended path after the thesis's post-processing, beyond the repulsion's reach.
  Path shorten(const geometry::CollisionChecker& known) const;

  PotentialFieldParameters parameters_;
  std::optional<Lattice> lattice_;
  std::optional<Wavefront> wave_;
  geometry::Point goal_;
  std::vector<geometry::Point> descended_;
};

PlannerDescription potential_field_description();

}  // namespace replan::planners
