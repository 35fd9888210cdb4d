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

std::size_t count(const ParameterValues& parameters, const char* name) {
  return static_cast<std::size_t>(std::llround(parameters.at(name)));
}

// Drops the intermediate nodes the robot drove through, then starts the path at the robot.
void follow_robot(EpnPath& path, geometry::Point robot, const std::vector<geometry::Point>& passed) {
  while (path.size() > 2 && std::find(passed.begin(), passed.end(), path.point(1)) != passed.end()) {
    path.erase_node(1);
  }
  if (path.point(0) != robot) path.move_node(0, robot);
}

EpnSettings epn_planner_settings(const ParameterValues& parameters) {
  EpnSettings settings = epn_settings(parameters);
  settings.restart_after = count(parameters, "restart_after");
  return settings;
}

}  // namespace

std::vector<ParameterDeclaration> epn_parameter_declarations() {
  return {
      {"population_size", 30, 2, 1000, true,
       "individuals in the population (not given in the thesis): enough variety for the eight operators while "
       "re-evaluating everyone after the robot moves costs a small part of a tick's budget"},
      {"random_nodes", 5, 1, 100, true,
       "most intermediate nodes of a random individual (not given in the thesis): about the turns of the shortest "
       "path across map 1"},
      {"weight_distance", 1, 0, 1000, false,
       "w_d of eq. 2.1: path length in map units is the unit every other term is weighed in"},
      {"weight_smoothness", 10, 0, 1e6, false,
       "w_s of eq. 2.1 (not given in the thesis): a right-angle turn next to a 10-unit segment costs about 1.6 "
       "units of length, so smoothness breaks ties between paths of about one length, as the robot turns in place"},
      {"weight_clearance", 10, 0, 1e6, false,
       "w_c of eq. 2.1 (not given in the thesis): a path within tau/2 of an obstacle costs 64 units of length, so a "
       "detour of a few robot widths buys room from moving obstacles"},
      {"desired_clearance", 10, 0, 100, false,
       "tau, the clearance in map units below which a segment is penalised (Xiao et al. 1997; value not given): one "
       "robot width, about 2.5 ticks of the fastest moving obstacle's travel"},
      {"clearance_steepness", 0.2, 0, 1, false,
       "a, per map unit, of the penalty e^{a(tau - g)} - 1 (Xiao et al. 1997; value not given): the penalty is "
       "e - 1 at tau/2 and e^2 - 1 at contact"},
      {"fine_tune_radius", 10, 0.01, 1000, false,
       "half-side in map units of mutate_1's moves (not given in the thesis): tau, the local clearance a path is "
       "asked to keep"},
      {"large_move_radius", 100, 1, 10000, false,
       "half-side in map units of mutate_2's moves (not given in the thesis): about a room of map 1, large "
       "against mutate_1's"},
      {"repair_margin", 5, 0.01, 1000, false,
       "map units by which repair passes outside the obstacle's corners (not given in the thesis): the robot's "
       "half-size, more than a tick of the fastest moving obstacle's travel (4.1 units)"},
      {"adaptation_period", 50, 1, 1e6, true,
       "operator applications between updates of the operator probabilities (not given in the thesis): enough to "
       "measure success ratios of a few percent"},
      {"adaptation_rate", 0.5, 0, 1, false,
       "share of the way each probability moves to the success ratios at an update (not given in the thesis): "
       "half, so one unlucky window does not undo the earlier ones"},
      {"probability_floor", 0.02, 0, 0.125, false,
       "least probability of any operator (not given in the thesis): a sixth of the even 1/8, so an operator "
       "useless now is still tried when the world changes"},
      {"memory_size", 0, 0, 100, true,
       "good ancestors each individual remembers (Trojanowski et al. 1997); 0, no memory, as the thesis reports "
       "only a small gain from it"},
      {"patience", 100, 1, 1e6, true,
       "generations without a gain after which a feasible population rests until the world comes nearer to the "
       "path followed: about what delete and smooth need to settle a path of a few tens of nodes"},
  };
}

EpnSettings epn_settings(const ParameterValues& parameters) {
  EpnSettings settings;
  settings.population.size = count(parameters, "population_size");
  settings.population.memory_size = count(parameters, "memory_size");
  settings.population.operators.fine_tune_radius = parameters.at("fine_tune_radius");
  settings.population.operators.large_move_radius = parameters.at("large_move_radius");
  settings.population.operators.repair_margin = parameters.at("repair_margin");
  settings.population.adaptation.period = count(parameters, "adaptation_period");
  settings.population.adaptation.rate = parameters.at("adaptation_rate");
  settings.population.adaptation.floor = parameters.at("probability_floor");
  settings.weights.distance = parameters.at("weight_distance");
  settings.weights.smoothness = parameters.at("weight_smoothness");
  settings.weights.clearance = parameters.at("weight_clearance");
  settings.weights.desired_clearance = parameters.at("desired_clearance");
  settings.weights.clearance_steepness = parameters.at("clearance_steepness");
  settings.random_nodes = count(parameters, "random_nodes");
  settings.patience = count(parameters, "patience");
  return settings;
}

EpnNavigator::EpnNavigator(const EpnSettings& settings, Random& random)
    : settings_(settings), population_(settings.population, random) {}

void EpnNavigator::seed(const std::vector<std::vector<geometry::Point>>& paths, const PlanningContext& context) {
  memo_.clear();
  for (const auto& path : paths) insert(path, context);
  seeded_ = true;
}

void EpnNavigator::insert(const std::vector<geometry::Point>& path, const PlanningContext& context) {
  EpnPath individual(path);
  individual.evaluate(EpnEvaluator(context.known, settings_.weights, &memo_));
  population_.add(std::move(individual));
}

void EpnNavigator::update(const PlanningContext& context, const Path& followed) {
  memo_.clear();
  const double grow = context.known.robot_half_size() + settings_.weights.desired_clearance + rounding_slack;
  std::vector<std::pair<geometry::Box, EpnPath::Change>> regions;
  for (const MovedObstacle& moved : context.changes.moved) {
    regions.emplace_back(geometry::inflate(joined_box(moved.before, moved.after), grow), EpnPath::Change::moved);
  }
  for (const geometry::Obstacle& appeared : context.changes.appeared) {
    regions.emplace_back(geometry::inflate(appeared.box, grow), EpnPath::Change::appeared);
  }
  // advance_robot() erased the waypoints it passed from the front of the path offered.
  std::vector<geometry::Point> passed;
  if (!offered_.empty() && followed.size() <= offered_.size()) {
    passed.assign(offered_.begin() + 1,
                  offered_.begin() + 1 + static_cast<std::ptrdiff_t>(offered_.size() - followed.size()));
  }
  for (EpnIndividual& individual : population_.individuals()) {
    follow_robot(individual.path, context.robot, passed);
    for (const auto& [region, change] : regions) individual.path.forget_near(region, change);
    for (EpnPath& ancestor : individual.memory) {
      follow_robot(ancestor, context.robot, passed);
      for (const auto& [region, change] : regions) ancestor.forget_near(region, change);
    }
  }
  population_.evaluate(EpnEvaluator(context.known, settings_.weights, &memo_));
  if (followed_) {
    const EpnPath& path = population_.individuals()[*followed_].path;
    if (!path.feasible() || path.clearance() > followed_clearance_) idle_generations_ = 0;
  }
  offered_.clear();
  resting_on_ = resting() ? followed_ : std::nullopt;
  followed_.reset();
}

void EpnNavigator::evolve(const PlanningContext& context, const Budget& budget, Random& random) {
  const EpnEvaluator evaluator(context.known, settings_.weights, &memo_);
  while (!budget.exhausted()) {
    if (population_.size() < settings_.population.size) {
      EpnPath individual =
          random_individual(context.robot, context.goal, settings_.random_nodes, context.known, random);
      individual.evaluate(evaluator);
      population_.add(std::move(individual));
      continue;
    }
    if (resting()) return;
    unfeasible_generations_ = population_.has_feasible() ? 0 : unfeasible_generations_ + 1;
    if (settings_.restart_after && unfeasible_generations_ > *settings_.restart_after) {
      restart();
      continue;
    }
    const EpnPath& best_before = population_.individuals()[population_.best()].path;
    const bool was_feasible = best_before.feasible();
    const double cost_before = best_before.cost();
    if (!population_.generation(evaluator, random)) return;
    const EpnPath& best = population_.individuals()[population_.best()].path;
    // The best never gets worse: offspring only replace the worst.
    const bool gained =
        (best.feasible() && !was_feasible) ||
        (best.feasible() == was_feasible && best.cost() < cost_before - least_gain * std::abs(cost_before));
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
  const bool keep_resting = resting_on_ && resting() && population_.individuals()[*resting_on_].path.feasible();
  const std::size_t best = keep_resting ? *resting_on_ : population_.best();
  const EpnPath& path = population_.individuals()[best].path;
  if (!path.feasible()) return Path({robot});
  offered_ = path.points();
  followed_ = best;
  followed_clearance_ = path.clearance();
  return Path(offered_);
}

EvolutionaryPlannerNavigator::EvolutionaryPlannerNavigator(PlannerSetup setup)
    : setup_(std::move(setup)), navigator_(epn_planner_settings(setup_.parameters), setup_.random) {}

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
  std::vector<ParameterDeclaration> parameters = epn_parameter_declarations();
  parameters.push_back(
      {"restart_after", 5000, 1, 1e9, true,
       "generations without a feasible individual before the population starts afresh at random (not given in the "
       "thesis): a fresh population on map 2 finds one within this many in 26 of 30 seeds (median about 400), so "
       "one that has not has likely converged on a way an obstacle closes; fewer throw away populations that a "
       "moving obstacle blocks for a moment"});
  return {"epn",
          "the Evolutionary Planner/Navigator: a population of random paths evolved by eight operators with "
          "adaptive probabilities; the robot follows the best one while it is feasible, and a population that finds "
          "nothing feasible for long starts afresh",
          std::move(parameters),
          [](PlannerSetup setup) { return std::make_unique<EvolutionaryPlannerNavigator>(std::move(setup)); }};
}

}  // namespace replan::planners
