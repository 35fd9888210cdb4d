// `epn`: the Evolutionary Planner/Navigator as the thesis describes it (Barriga 2009, §2.8,
// algorithm 2.9), after Xiao, Michalewicz & Zhang (1996, "EP/N: operator performance and
// self-tuning"), Xiao, Michalewicz, Zhang & Trojanowski (1997, "Adaptive EP/N for mobile
// robots"), Xiao (1997, Handbook of Evolutionary Computation G3.6, for eq. 2.2) and
// Trojanowski & Xiao (1997, "Adding memory to the EP/N"). The thesis's text is the
// specification: its eq. 2.1 and 2.2, its account of the eight operators and algorithm 2.9.
// The population starts random; every tick the navigator moves every individual's first
// node to the robot, re-evaluates what the world's changes touched, runs generations, and
// offers the best individual to follow when it is feasible (the robot waits otherwise).
// The pieces: epn_path.h (individual, evaluations), epn_operators.h, epn_population.h.
//
// Where neither the thesis nor the papers decide:
// - An individual also drops the nodes the robot drove through this tick: they are behind
//   it now.
// - The random individuals are made and evaluated within the ticks' budgets, a few a tick
//   if need be, before generations begin.
// - Generations stop for the tick when the best individual is feasible and has not
//   improved by a thousandth for `patience` generations, so a settled population costs
//   only its re-evaluation; it wakes when the path offered last loses its feasibility or
//   an obstacle comes nearer to it (its clearance penalty grows).
// - A change's footprint is grown by the robot's half-size, τ and one unit for rounding
//   before it is compared with the segments (epn_path.h).
// - `epn` starts a new random population when its population has had no feasible path
//   for `restart_after` generations: an unfeasible population converges on paths that all
//   cross the same obstacle, where eq. 2.2 is flat, and on a maze whose way a revealed
//   obstacle closed it stays there for good. The generations to a first feasible path are
//   heavy-tailed (on map 2 from the start: median about 400, a few runs over 10^5), so
//   starting afresh is faster than waiting. `rrt-epn` rescues its population with RRT
//   instead.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "planners/core/planner.h"
#include "planners/core/planner_description.h"
#include "planners/epn/epn_parameters.h"
#include "planners/epn/epn_population.h"

namespace replan::planners {

struct EpnSettings {
  EpnPopulationSettings population;
  EpnWeights weights;
  std::size_t random_nodes = 5;  // most intermediate nodes of a random individual
  std::size_t patience = 100;    // generations without a gain before the navigator rests
  // Generations without a feasible individual before a new random population; none: never.
  std::optional<std::size_t> restart_after;
};

// The settings the parameters `epn` and `rrt-epn` share give.
EpnSettings epn_settings(const EpnParameters& parameters);

// EP/N's navigation over a population, for `epn` and `rrt-epn`.
class EpnNavigator {
 public:
  EpnNavigator(const EpnSettings& settings, Random& random);

  bool seeded() const { return seeded_; }
  // The first individuals (robot first, goal last); evolve() adds random ones up to the
  // population's size.
  void seed(const std::vector<std::vector<geometry::Point>>& paths, const PlanningContext& context);
  // A new individual in place of the worst.
  void insert(const std::vector<geometry::Point>& path, const PlanningContext& context);
  // Brings every individual up to date with the robot's position (`followed` is the
  // offered path as the robot left it) and with the world's changes. The first call of
  // each tick after seed(): the world is taken to stay as it is until the next.
  void update(const PlanningContext& context, const Path& followed);
  // Random individuals until the population is full, then generations until the budget
  // is exhausted or the population has settled.
  void evolve(const PlanningContext& context, const Budget& budget, Random& random);

  bool has_feasible() const { return population_.has_feasible(); }
  // The best individual if it is feasible (while the population rests, the one followed
  // so far if it still is), else the robot's position alone; remembered, so that the next
  // update knows which waypoints the robot drove through.
  Path offer(geometry::Point robot);

  const EpnPopulation& population() const { return population_; }
  // How many times the population started afresh (`restart_after`).
  std::uint64_t restarts() const { return restarts_; }

 private:
  // Feasible and without a gain for `patience` generations: no more evolution until the
  // world comes nearer to the path followed.
  bool resting() const;
  // A new random population in place of one that has found nothing feasible for long.
  void restart();
  // Evaluations with what is known of the world of the current tick.
  EpnEvaluator evaluator_for(const PlanningContext& context);

  EpnSettings settings_;
  EpnPopulation population_;
  EpnSegmentMemo memo_;                                      // for the world of the current tick
  EpnObstacleBoxes boxes_;                                   // filed for the world of the current tick
  std::vector<const EpnPath::ChangedRegion*> near_regions_;  // for forget_near, kept for its capacity
  bool seeded_ = false;
  std::vector<geometry::Point> offered_;
  std::optional<std::size_t> followed_;  // the individual offered
  // The one offered last while the population rests: it is followed on, rather than
  // whichever is best after the robot's step, or two near-equal paths that each look
  // better from the other's direction keep the robot going back and forth for ever.
  std::optional<std::size_t> resting_on_;
  double followed_clearance_ = 0;  // its clearance penalty then
  std::size_t idle_generations_ = 0;
  std::size_t unfeasible_generations_ = 0;  // since the population last held a feasible path
  std::uint64_t restarts_ = 0;
};

struct EpnPlannerParameters : EpnParameters {
  std::size_t restart_after = 5000;
};

// The planner `epn`.
class EvolutionaryPlannerNavigator final : public Planner {
 public:
  EvolutionaryPlannerNavigator(PlannerSetup setup, const EpnPlannerParameters& parameters);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<geometry::Segment>&) const override {}

 private:
  PlannerSetup setup_;
  EpnNavigator navigator_;
};

PlannerDescription epn_description();

}  // namespace replan::planners
