// EP/N's eight operators (Xiao et al. 1996; thesis §2.8, figure operators.png). Each
// takes evaluated parents and returns offspring to be evaluated, or nothing when it
// cannot work on the parent (mutate_1 failing to keep the path feasible, delete declining
// a node it may not delete). The robot's node and the goal never move.
//
// Where neither the thesis nor the paper decides:
// - One node per application: mutate_1, mutate_2, delete and smooth pick one intermediate
//   node uniformly (smooth: in proportion to its turn angle), insert-delete and repair one
//   unfeasible segment uniformly.
// - mutate_1 moves its node uniformly in the square of half-side `fine_tune_radius` around
//   it and keeps the move only if both segments at the node are free (two checks), so the
//   path stays feasible.
// - mutate_2 moves its node uniformly in the square of half-side `large_move_radius`
//   around it, inside the map.
// - insert-delete puts its new node uniformly in the square of half-side half the
//   segment's length (at least `fine_tune_radius`) around a uniform point of the segment,
//   then deletes every node known to be inside an obstacle.
// - delete on a feasible path deletes the node for certain when its neighbours see each
//   other (one check), else with probability 1/2; on an unfeasible path, always.
// - smooth puts its two nodes uniformly in the half of each segment next to the node.
// - repair pulls the segment around the first obstacle region it crosses (epn_path.h):
//   the corners of the region's box, grown by `repair_margin`, on one side of the segment,
//   as the convex chain from one end to the other; the shorter side is taken with the
//   probability of the other side's share of both lengths.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "geometry/base/random.h"
#include "planners/epn/epn_path.h"

namespace replan::planners {

enum class EpnOperator { crossover, mutate_1, mutate_2, insert_delete, delete_node, swap, smooth, repair };
inline constexpr std::size_t epn_operator_count = 8;
inline constexpr std::array<EpnOperator, epn_operator_count> epn_operators{
    EpnOperator::crossover,   EpnOperator::mutate_1, EpnOperator::mutate_2, EpnOperator::insert_delete,
    EpnOperator::delete_node, EpnOperator::swap,     EpnOperator::smooth,   EpnOperator::repair};

std::string_view to_string(EpnOperator op);

struct EpnOperatorSettings {
  double fine_tune_radius = 10;    // map units
  double large_move_radius = 100;  // map units
  double repair_margin = 5;        // map units
};

// What the operators work with.
struct EpnOperatorTools {
  const EpnEvaluator& evaluator;
  Random& random;
  const EpnOperatorSettings& settings;
};

// Whether the operator can work on the evaluated parent: mutate_1 and smooth need a
// feasible path with an intermediate node, insert-delete and repair an unfeasible path,
// mutate_2 and delete an intermediate node, swap two; crossover takes any path. Inline:
// every generation asks it of every individual.
inline bool can_apply(EpnOperator op, const EpnPath& parent) {
  const std::size_t intermediate_nodes = parent.size() - 2;
  switch (op) {
    case EpnOperator::crossover:
      return true;
    case EpnOperator::mutate_1:
    case EpnOperator::smooth:
      return parent.feasible() && intermediate_nodes >= 1;
    case EpnOperator::insert_delete:
    case EpnOperator::repair:
      return !parent.feasible();
    case EpnOperator::mutate_2:
    case EpnOperator::delete_node:
      return intermediate_nodes >= 1;
    case EpnOperator::swap:
      return intermediate_nodes >= 2;
  }
  return false;
}

// Cuts each parent in two at random and recombines the parts: the first part of `first`
// with the second part of `second`, the first part of `second` with the second part of
// `first`.
std::array<EpnPath, 2> crossover(const EpnPath& first, const EpnPath& second, Random& random);
std::optional<EpnPath> mutate_1(const EpnPath& parent, const EpnOperatorTools& tools);
std::optional<EpnPath> mutate_2(const EpnPath& parent, const EpnOperatorTools& tools);
std::optional<EpnPath> insert_delete(const EpnPath& parent, const EpnOperatorTools& tools);
std::optional<EpnPath> delete_node(const EpnPath& parent, const EpnOperatorTools& tools);
std::optional<EpnPath> swap_nodes(const EpnPath& parent, const EpnOperatorTools& tools);
std::optional<EpnPath> smooth(const EpnPath& parent, const EpnOperatorTools& tools);
std::optional<EpnPath> repair(const EpnPath& parent, const EpnOperatorTools& tools);

// Any operator but crossover, by name.
std::optional<EpnPath> apply_to_one(EpnOperator op, const EpnPath& parent, const EpnOperatorTools& tools);

}  // namespace replan::planners
