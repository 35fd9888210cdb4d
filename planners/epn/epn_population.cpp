#include "planners/epn/epn_population.h"

#include <algorithm>
#include <numeric>

#include "planners/core/sampling.h"

namespace replan::planners {
namespace {

std::uint8_t operator_bit(EpnOperator op) { return static_cast<std::uint8_t>(1u << static_cast<std::size_t>(op)); }

// A bit for each operator that can work on the path.
std::uint8_t suited_operators(const EpnPath& path) {
  std::uint8_t suited = 0;
  for (const EpnOperator op : epn_operators) {
    if (can_apply(op, path)) suited |= operator_bit(op);
  }
  return suited;
}

}  // namespace

OperatorProbabilities::OperatorProbabilities(const EpnAdaptation& adaptation, Random& random)
    : adaptation_(adaptation) {
  for (double& share : shares_) share = random.uniform01();
  normalise();
}

double OperatorProbabilities::of(EpnOperator op) const {
  const double floor = adaptation_.floor;
  return floor + (1 - floor * static_cast<double>(epn_operator_count)) * shares_[static_cast<std::size_t>(op)];
}

EpnOperator OperatorProbabilities::draw(const std::array<bool, epn_operator_count>& usable, Random& random) const {
  double total = 0;
  for (const EpnOperator op : epn_operators) total += usable[static_cast<std::size_t>(op)] ? of(op) : 0;
  double pick = random.uniform(0, total);
  EpnOperator chosen = EpnOperator::crossover;
  for (const EpnOperator op : epn_operators) {
    if (!usable[static_cast<std::size_t>(op)]) continue;
    chosen = op;
    if (pick < of(op)) break;
    pick -= of(op);
  }
  return chosen;
}

void OperatorProbabilities::record(EpnOperator op, bool success) {
  ++applied_[static_cast<std::size_t>(op)];
  if (success) ++succeeded_[static_cast<std::size_t>(op)];
  if (++recorded_ < adaptation_.period) return;
  adapt();
  recorded_ = 0;
  applied_.fill(0);
  succeeded_.fill(0);
}

void OperatorProbabilities::adapt() {
  std::array<double, epn_operator_count> ratio{};
  double applied_share = 0;
  double ratio_total = 0;
  for (std::size_t j = 0; j < epn_operator_count; ++j) {
    if (applied_[j] == 0) continue;
    ratio[j] = static_cast<double>(succeeded_[j]) / static_cast<double>(applied_[j]);
    applied_share += shares_[j];
    ratio_total += ratio[j];
  }
  // With no success in the window there is nothing to follow.
  if (!(ratio_total > 0)) return;
  for (std::size_t j = 0; j < epn_operator_count; ++j) {
    if (applied_[j] == 0) continue;
    const double target = applied_share * ratio[j] / ratio_total;
    shares_[j] += adaptation_.rate * (target - shares_[j]);
  }
  normalise();
}

void OperatorProbabilities::normalise() {
  const double total = std::accumulate(shares_.begin(), shares_.end(), 0.0);
  for (double& share : shares_) share = total > 0 ? share / total : 1.0 / static_cast<double>(epn_operator_count);
}

EpnPopulation::EpnPopulation(const EpnPopulationSettings& settings, Random& random)
    : settings_(settings), probabilities_(settings.adaptation, random) {}

void EpnPopulation::add(EpnPath path) {
  if (individuals_.size() < settings_.size) {
    individuals_.push_back({std::move(path), {}});
    rerank(individuals_.size() - 1);
  } else {
    const std::size_t replaced = worst();
    individuals_[replaced] = {std::move(path), {}};
    rerank(replaced);
  }
}

void EpnPopulation::clear() {
  individuals_.clear();
  ranking_.clear();
  suited_.clear();
  ranked_ = true;
}

bool EpnPopulation::ranks_before(std::size_t a, std::size_t b) const {
  const EpnPath& first = individuals_[a].path;
  const EpnPath& second = individuals_[b].path;
  return is_better(first, second) || (!is_better(second, first) && a < b);
}

const std::vector<std::size_t>& EpnPopulation::ranking() const {
  if (!ranked_) {
    ranking_.resize(individuals_.size());
    std::iota(ranking_.begin(), ranking_.end(), std::size_t{0});
    std::sort(ranking_.begin(), ranking_.end(), [this](std::size_t a, std::size_t b) { return ranks_before(a, b); });
    suited_.resize(individuals_.size());
    for (std::size_t i = 0; i < individuals_.size(); ++i) suited_[i] = suited_operators(individuals_[i].path);
    ranked_ = true;
  }
  return ranking_;
}

void EpnPopulation::rerank(std::size_t i) {
  if (!ranked_) return;  // sorted afresh when next asked
  if (i >= suited_.size()) suited_.resize(i + 1);
  suited_[i] = suited_operators(individuals_[i].path);
  const auto held = std::find(ranking_.begin(), ranking_.end(), i);
  if (held != ranking_.end()) ranking_.erase(held);
  const auto place =
      std::lower_bound(ranking_.begin(), ranking_.end(), i,
                       [this](std::size_t ranked, std::size_t added) { return ranks_before(ranked, added); });
  ranking_.insert(place, i);
}

// best() and worst() answer as the scans of the population did: the first index among
// the equally best, and among the equally worst.
std::size_t EpnPopulation::best() const { return ranking().front(); }

std::size_t EpnPopulation::worst(std::optional<std::size_t> spared) const {
  const std::vector<std::size_t>& order = ranking();
  std::size_t k = order.size() - 1;
  if (order[k] == spared) --k;
  const EpnPath& last = individuals_[order[k]].path;
  std::size_t worst = order[k];
  // Back over the equally worst, whose indices fall towards the front.
  while (k-- > 0) {
    if (order[k] == spared) continue;
    const EpnPath& path = individuals_[order[k]].path;
    if (is_better(path, last)) break;
    worst = order[k];
  }
  return worst;
}

bool EpnPopulation::has_feasible() const {
  return std::any_of(individuals_.begin(), individuals_.end(),
                     [](const EpnIndividual& individual) { return individual.path.feasible(); });
}

void EpnPopulation::evaluate(const EpnEvaluator& evaluator) {
  for (EpnIndividual& individual : individuals_) {
    if (individual.path.evaluated()) continue;
    const bool was_feasible = individual.path.feasible();
    individual.path.evaluate(evaluator);
    if (!was_feasible || individual.path.feasible() || individual.memory.empty()) continue;
    EpnPath* recalled = nullptr;
    for (EpnPath& ancestor : individual.memory) {
      if (ancestor.point(0) != individual.path.point(0)) ancestor.move_node(0, individual.path.point(0));
      ancestor.evaluate(evaluator);
      if (!recalled || is_better(ancestor, *recalled)) recalled = &ancestor;
    }
    if (is_better(*recalled, individual.path)) std::swap(*recalled, individual.path);
  }
  ranked_ = false;
}

void EpnPopulation::gather_candidates(std::optional<EpnOperator> op, std::optional<std::size_t> excluded) {
  candidates_.clear();
  for (const std::size_t i : ranking()) {
    if (i != excluded && (!op || (suited_[i] & operator_bit(*op)) != 0)) candidates_.push_back(i);
  }
}

std::size_t EpnPopulation::select(Random& random) const {
  const std::size_t m = candidates_.size();
  std::size_t pick = static_cast<std::size_t>(random.below(m * (m + 1) / 2));
  std::size_t rank = 0;
  while (pick >= m - rank) pick -= m - rank++;
  return candidates_[rank];
}

std::vector<EpnPath> EpnPopulation::inherited_memory(const EpnIndividual& parent) const {
  if (settings_.memory_size == 0) return {};
  std::vector<EpnPath> memory = parent.memory;
  if (parent.path.feasible()) memory.push_back(parent.path);
  if (memory.size() > settings_.memory_size) {
    memory.erase(memory.begin(), memory.end() - static_cast<std::ptrdiff_t>(settings_.memory_size));
  }
  return memory;
}

std::optional<std::size_t> EpnPopulation::replace_worst(EpnPath child, std::vector<EpnPath> memory,
                                                        std::optional<std::size_t> spared) {
  const std::size_t replaced = worst(spared);
  if (is_better(individuals_[replaced].path, child)) return std::nullopt;
  individuals_[replaced] = {std::move(child), std::move(memory)};
  rerank(replaced);
  return replaced;
}

std::optional<EpnGeneration> EpnPopulation::generation(const EpnEvaluator& evaluator, Random& random) {
  ranking();  // brings suited_ up to date too
  const std::uint8_t suited_by_any =
      std::accumulate(suited_.begin(), suited_.end(), std::uint8_t{0},
                      [](std::uint8_t sum, std::uint8_t suited) { return static_cast<std::uint8_t>(sum | suited); });
  std::array<bool, epn_operator_count> usable{};
  bool any_usable = false;
  for (const EpnOperator op : epn_operators) {
    const bool suits =
        op == EpnOperator::crossover ? individuals_.size() >= 2 : (suited_by_any & operator_bit(op)) != 0;
    usable[static_cast<std::size_t>(op)] = suits;
    any_usable = any_usable || suits;
  }
  if (!any_usable) return std::nullopt;
  const EpnOperator op = probabilities_.draw(usable, random);
  EpnGeneration result{op};

  if (op == EpnOperator::crossover) {
    gather_candidates(std::nullopt, std::nullopt);
    const std::size_t first = select(random);
    gather_candidates(std::nullopt, first);
    const std::size_t second = select(random);
    std::array<EpnPath, 2> children = crossover(individuals_[first].path, individuals_[second].path, random);
    for (EpnPath& child : children) child.evaluate(evaluator);
    const EpnPath& better_parent = is_better(individuals_[second].path, individuals_[first].path)
                                       ? individuals_[second].path
                                       : individuals_[first].path;
    result.produced = true;
    result.success = is_better(children[0], better_parent) || is_better(children[1], better_parent);
    probabilities_.record(op, result.success);
    std::vector<EpnPath> first_memory = inherited_memory(individuals_[first]);
    std::vector<EpnPath> second_memory = inherited_memory(individuals_[second]);
    const auto placed = replace_worst(std::move(children[0]), std::move(first_memory), std::nullopt);
    replace_worst(std::move(children[1]), std::move(second_memory), placed);
    return result;
  }

  gather_candidates(op, std::nullopt);
  const std::size_t parent = select(random);
  const EpnOperatorTools tools{evaluator, random, settings_.operators};
  std::optional<EpnPath> child = apply_to_one(op, individuals_[parent].path, tools);
  if (!child) {
    probabilities_.record(op, false);
    return result;
  }
  child->evaluate(evaluator);
  result.produced = true;
  result.success = is_better(*child, individuals_[parent].path);
  probabilities_.record(op, result.success);
  replace_worst(std::move(*child), inherited_memory(individuals_[parent]), std::nullopt);
  return result;
}

EpnPath random_individual(geometry::Point start, geometry::Point goal, std::size_t most_nodes,
                          const geometry::CollisionChecker& known, Random& random) {
  const std::size_t nodes = 1 + static_cast<std::size_t>(random.below(most_nodes));
  std::vector<geometry::Point> points{start};
  for (std::size_t i = 0; i < nodes; ++i) points.push_back(sample_uniform(known, random));
  points.push_back(goal);
  return EpnPath(points);
}

}  // namespace replan::planners
