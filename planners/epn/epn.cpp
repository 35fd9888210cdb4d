#include "planners/epn/epn.h"

#include <algorithm>
#include <cmath>

#include "geometry/exact/box_ops.h"

namespace replan::planners {
namespace {

// Gains smaller than this share of the best cost are mutate_1's fine tuning, not worth
// waking the navigator for.
constexpr double least_gain = 1e-3;

// Rounding of the clearance probes' offsets, far below a map unit.
constexpr double rounding_slack = 1;

// Drops the intermediate nodes the robot drove through, then starts the path at the robot.
void follow_robot(EpnPath& path, geometry::Point robot, const std::vector<geometry::Point>& passed) {
  while (path.size() > 2 && std::find(passed.begin(), passed.end(), path.point(1)) != passed.end()) {
    path.erase_node(1);
  }
  if (path.point(0) != robot) path.move_node(0, robot);
}

EpnSettings epn_planner_settings(const EpnPlannerParameters& parameters) {
  EpnSettings settings = epn_settings(parameters);
  settings.restart_after = parameters.restart_after;
  return settings;
}

const ParameterTable<EpnPlannerParameters>& epn_parameter_table() {
  using Table = ParameterTable<EpnPlannerParameters>;
  static const Table table = [] {
    std::vector<Table::Entry> entries = epn_parameter_entries<EpnPlannerParameters>();
    entries.push_back(Table::integer(
        "restart_after", 1, 1e9, [](auto& s) -> auto& { return s.restart_after; },
        "generations without a feasible individual before the population starts afresh at random (not given in "
        "the thesis): a fresh population on map 2 finds one within this many in 26 of 30 seeds (median about 400), "
        "so one that has not has likely converged on a way an obstacle closes; fewer throw away populations that a "
        "moving obstacle blocks for a moment"));
    return Table(std::move(entries));
  }();
  return table;
}

}  // namespace

EpnSettings epn_settings(const EpnParameters& parameters) {
  EpnSettings settings;
  settings.population.size = parameters.population_size;
  settings.population.memory_size = parameters.memory_size;
  settings.population.operators.fine_tune_radius = parameters.fine_tune_radius;
  settings.population.operators.large_move_radius = parameters.large_move_radius;
  settings.population.operators.repair_margin = parameters.repair_margin;
  settings.population.adaptation.period = parameters.adaptation_period;
  settings.population.adaptation.rate = parameters.adaptation_rate;
  settings.population.adaptation.floor = parameters.probability_floor;
  settings.weights.distance = parameters.weight_distance;
  settings.weights.smoothness = parameters.weight_smoothness;
  settings.weights.clearance = parameters.weight_clearance;
  settings.weights.desired_clearance = parameters.desired_clearance;
  settings.weights.clearance_steepness = parameters.clearance_steepness;
  settings.random_nodes = parameters.random_nodes;
  settings.patience = parameters.patience;
  return settings;
}

EpnNavigator::EpnNavigator(const EpnSettings& settings, Random& random)
    : settings_(settings), population_(settings.population, random) {}

EpnEvaluator EpnNavigator::evaluator_for(const PlanningContext& context) {
  return EpnEvaluator(context.known, settings_.weights, &memo_, &boxes_);
}

void EpnNavigator::seed(const std::vector<std::vector<geometry::Point>>& paths, const PlanningContext& context) {
  memo_.clear();
  boxes_.file(context.known);
  for (const auto& path : paths) insert(path, context);
  seeded_ = true;
}

void EpnNavigator::insert(const std::vector<geometry::Point>& path, const PlanningContext& context) {
  EpnPath individual(path);
  individual.evaluate(evaluator_for(context));
  population_.add(std::move(individual));
}

void EpnNavigator::update(const PlanningContext& context, const Path& followed) {
  memo_.clear();
  boxes_.file(context.known);
  const double grow = context.known.robot_half_size() + settings_.weights.desired_clearance + rounding_slack;
  std::vector<EpnPath::ChangedRegion> regions;
  for (const MovedObstacle& moved : context.changes.moved) {
    regions.push_back({geometry::inflate(joined_box(moved.before, moved.after), grow), EpnPath::Change::moved});
  }
  for (const geometry::Obstacle& appeared : context.changes.appeared) {
    regions.push_back({geometry::inflate(appeared.box, grow), EpnPath::Change::appeared});
  }
  // advance_robot() erased the waypoints it passed from the front of the path offered.
  std::vector<geometry::Point> passed;
  if (!offered_.empty() && followed.size() <= offered_.size()) {
    passed.assign(offered_.begin() + 1,
                  offered_.begin() + 1 + static_cast<std::ptrdiff_t>(offered_.size() - followed.size()));
  }
  for (EpnIndividual& individual : population_.individuals()) {
    follow_robot(individual.path, context.robot, passed);
    individual.path.forget_near(regions, near_regions_);
    for (EpnPath& ancestor : individual.memory) {
      follow_robot(ancestor, context.robot, passed);
      ancestor.forget_near(regions, near_regions_);
    }
  }
  population_.evaluate(evaluator_for(context));
  if (followed_) {
    const EpnPath& path = population().individuals()[*followed_].path;
    if (!path.feasible() || path.clearance() > followed_clearance_) idle_generations_ = 0;
  }
  offered_.clear();
  resting_on_ = resting() ? followed_ : std::nullopt;
  followed_.reset();
}

void EpnNavigator::evolve(const PlanningContext& context, const Budget& budget, Random& random) {
  const EpnEvaluator evaluator = evaluator_for(context);
  struct Standing {
    bool feasible;
    double cost;
  };
  const auto best_standing = [&] {
    // Read through the const view: the mutable one would have the population rank afresh.
    const EpnPath& best = population().individuals()[population_.best()].path;
    return Standing{best.feasible(), best.cost()};
  };
  // The best's standing after a generation is the next one's before it: only generations,
  // new individuals and restarts change the population.
  std::optional<Standing> after;
  while (!budget.exhausted()) {
    if (population_.size() < settings_.population.size) {
      EpnPath individual =
          random_individual(context.robot, context.goal, settings_.random_nodes, context.known, random);
      individual.evaluate(evaluator);
      population_.add(std::move(individual));
      after.reset();
      continue;
    }
    if (resting()) return;
    unfeasible_generations_ = population_.has_feasible() ? 0 : unfeasible_generations_ + 1;
    if (settings_.restart_after && unfeasible_generations_ > *settings_.restart_after) {
      restart();
      after.reset();
      continue;
    }
    const Standing before = after ? *after : best_standing();
    if (!population_.generation(evaluator, random)) return;
    after = best_standing();
    // The best never gets worse: offspring only replace the worst.
    const bool gained =
        (after->feasible && !before.feasible) ||
        (after->feasible == before.feasible && after->cost < before.cost - least_gain * std::abs(before.cost));
    idle_generations_ = gained ? 0 : idle_generations_ + 1;
  }
}

void EpnNavigator::restart() {
  population_.clear();
  unfeasible_generations_ = 0;
  idle_generations_ = 0;
  resting_on_.reset();
  followed_.reset();
  ++restarts_;
}

bool EpnNavigator::resting() const { return idle_generations_ >= settings_.patience && population_.has_feasible(); }

Path EpnNavigator::offer(geometry::Point robot) {
  offered_.clear();
  followed_.reset();
  if (population_.size() == 0) return Path({robot});
  const bool keep_resting = resting_on_ && resting() && population().individuals()[*resting_on_].path.feasible();
  const std::size_t best = keep_resting ? *resting_on_ : population_.best();
  const EpnPath& path = population().individuals()[best].path;
  if (!path.feasible()) return Path({robot});
  offered_ = path.points();
  followed_ = best;
  followed_clearance_ = path.clearance();
  return Path(offered_);
}

EvolutionaryPlannerNavigator::EvolutionaryPlannerNavigator(PlannerSetup setup, const EpnPlannerParameters& parameters)
    : setup_(std::move(setup)), navigator_(epn_planner_settings(parameters), setup_.random) {}

void EvolutionaryPlannerNavigator::plan(const PlanningContext& context, const Budget& budget) {
  if (navigator_.seeded()) {
    navigator_.update(context, path_);
  } else {
    navigator_.seed({}, context);
  }
  navigator_.evolve(context, budget, setup_.random);
  restarts_ = 1 + navigator_.restarts();  // the first population is started from scratch too
  path_ = navigator_.offer(context.robot);
}

PlannerDescription epn_description() {
  return {"epn",
          "the Evolutionary Planner/Navigator: a population of random paths evolved by eight operators with "
          "adaptive probabilities; the robot follows the best one while it is feasible, and a population that finds "
          "nothing feasible for long starts afresh",
          epn_parameter_table().declarations(), planner_factory<EvolutionaryPlannerNavigator>(epn_parameter_table())};
}

}  // namespace replan::planners
