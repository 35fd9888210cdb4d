// EP/N's population (Xiao et al. 1997; thesis §2.8, algorithm 2.9): one generation
// selects an operator by its probability and parents from the population, evaluates the
// offspring and lets it replace the worst individual. The operator probabilities start
// random and follow each operator's success ratio (Xiao et al. 1996); each individual may
// keep a memory of its good ancestors (Trojanowski et al. 1997).
//
// Where neither the thesis nor the papers decide:
// - Parents are chosen by linear ranking among the individuals the operator can work on
//   (the best of m has weight m, the worst 1); crossover's second parent likewise among
//   the others. An operator is drawn only among those that some individual suits.
// - Offspring replace the worst individual, as algorithm 2.9 says, unless they are worse
//   than it: replacing it then would only lose it. An operator succeeds when its offspring
//   is better than its parent (for crossover, when either child is better than the better
//   parent).
// - Every `period` applications, each operator applied in that window moves its share
//   `rate` of the way to its part, by success ratio, of the shares the applied operators
//   hold together; operators not applied keep theirs. A probability is `floor` plus the
//   rest in proportion to the shares, so no operator is lost for good.
// - Memory: an offspring inherits its parent's memory, to which the parent is added when
//   it is feasible (the oldest goes when full). An individual that a change of the world
//   made unfeasible takes its best remembered ancestor if that is better now.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/base/random.h"
#include "planners/epn/epn_operators.h"
#include "planners/epn/epn_path.h"

namespace replan::planners {

struct EpnAdaptation {
  std::size_t period = 50;  // operator applications between two updates
  double rate = 0.5;
  double floor = 0.02;
};

class OperatorProbabilities {
 public:
  // Random at the start, as in Xiao et al.
  OperatorProbabilities(const EpnAdaptation& adaptation, Random& random);

  // floor + (1 - 8 floor) x the operator's share.
  double of(EpnOperator op) const;
  // One operator among the usable ones (at least one), by probability.
  EpnOperator draw(const std::array<bool, epn_operator_count>& usable, Random& random) const;
  // Counts an application; every `period` of them the probabilities adapt.
  void record(EpnOperator op, bool success);

 private:
  void adapt();
  void normalise();

  EpnAdaptation adaptation_;
  std::array<double, epn_operator_count> shares_{};  // sum to 1
  std::array<std::size_t, epn_operator_count> applied_{};
  std::array<std::size_t, epn_operator_count> succeeded_{};
  std::size_t recorded_ = 0;
};

struct EpnIndividual {
  EpnPath path;
  std::vector<EpnPath> memory;  // good ancestors, oldest first
};

struct EpnPopulationSettings {
  std::size_t size = 30;
  std::size_t memory_size = 0;  // 0: no memory
  EpnOperatorSettings operators;
  EpnAdaptation adaptation;
};

// What one generation did.
struct EpnGeneration {
  EpnOperator op;
  bool produced = false;  // the operator gave offspring
  bool success = false;   // better than its parent(s)
};

class EpnPopulation {
 public:
  EpnPopulation(const EpnPopulationSettings& settings, Random& random);

  // The evaluated path joins while the population is short of its size; after that it
  // replaces the worst individual.
  void add(EpnPath path);
  std::size_t size() const { return individuals_.size(); }
  // Drops every individual; the operator probabilities stay as they have adapted.
  void clear();
  const std::vector<EpnIndividual>& individuals() const { return individuals_; }
  // Navigation edits individuals in place (new robot position, changes of the world);
  // evaluate() then brings them up to date. The ranking is made afresh when next asked.
  std::vector<EpnIndividual>& individuals() {
    ranked_ = false;
    return individuals_;
  }
  // The best individual's index; the population is not empty and evaluated.
  std::size_t best() const;
  bool has_feasible() const;

  // Re-evaluates what edits and changes of the world left stale; with memory, an
  // individual that was feasible and is no longer takes its best remembered ancestor if
  // that is better now.
  void evaluate(const EpnEvaluator& evaluator);
  // One generation of algorithm 2.9; nullopt when no operator suits any individual.
  std::optional<EpnGeneration> generation(const EpnEvaluator& evaluator, Random& random);

  const OperatorProbabilities& probabilities() const { return probabilities_; }

 private:
  std::size_t worst(std::optional<std::size_t> spared = std::nullopt) const;
  // Whether individual a comes before b in the ranking: is_better, equals by index. A
  // strict total order, so ranks are unique.
  bool ranks_before(std::size_t a, std::size_t b) const;
  // Every index, best first; sorted afresh after edits it did not see (and suited_ made
  // afresh with it).
  const std::vector<std::size_t>& ranking() const;
  // Individual i is new or has changed: moves it to its rank.
  void rerank(std::size_t i);
  // Into candidates_, best first: the individuals `op` can work on (all when none), but
  // `excluded`.
  void gather_candidates(std::optional<EpnOperator> op, std::optional<std::size_t> excluded);
  // Linear ranking among candidates_.
  std::size_t select(Random& random) const;
  // What a child of `parent` remembers.
  std::vector<EpnPath> inherited_memory(const EpnIndividual& parent) const;
  // Replaces the worst individual (other than `spared`) by `child` unless the child is
  // worse; returns the index replaced.
  std::optional<std::size_t> replace_worst(EpnPath child, std::vector<EpnPath> memory,
                                           std::optional<std::size_t> spared);

  EpnPopulationSettings settings_;
  OperatorProbabilities probabilities_;
  std::vector<EpnIndividual> individuals_;
  // The ranking, kept as individuals come and go, so that a generation finds the best,
  // the worst and a parent of any rank without sorting or scanning the population.
  mutable std::vector<std::size_t> ranking_;
  mutable bool ranked_ = true;  // ranking_ holds every individual in order
  // By individual, a bit for each operator that can work on it (can_apply): what every
  // generation asks of every individual, kept with the ranking as individuals change.
  mutable std::vector<std::uint8_t> suited_;
  std::vector<std::size_t> candidates_;  // kept for its capacity
};

// A random individual from `start` to `goal` (Xiao et al.'s initialisation): 1 to
// `most_nodes` intermediate nodes uniform over the map.
EpnPath random_individual(geometry::Point start, geometry::Point goal, std::size_t most_nodes,
                          const geometry::CollisionChecker& known, Random& random);

}  // namespace replan::planners
