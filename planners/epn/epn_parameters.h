// The parameters `epn` and `rrt-epn` share, as one struct whose defaults are the declared
// ones, and their table entries, a template over the planner's parameter struct (which
// derives from EpnParameters).
#pragma once

#include <cstddef>
#include <vector>

#include "planners/core/parameter_table.h"

namespace replan::planners {

struct EpnParameters {
  std::size_t population_size = 30;
  std::size_t random_nodes = 5;
  double weight_distance = 1;
  double weight_smoothness = 10;
  double weight_clearance = 10;
  double desired_clearance = 10;
  double clearance_steepness = 0.2;
  double fine_tune_radius = 10;
  double large_move_radius = 100;
  double repair_margin = 5;
  std::size_t adaptation_period = 50;
  double adaptation_rate = 0.5;
  double probability_floor = 0.02;
  std::size_t memory_size = 0;
  std::size_t patience = 100;
};

template <typename Settings>
std::vector<typename ParameterTable<Settings>::Entry> epn_parameter_entries() {
  using Table = ParameterTable<Settings>;
  return {
      Table::integer(
          "population_size", 2, 1000, [](auto& s) -> auto& { return s.population_size; },
          "individuals in the population (not given in the thesis): enough variety for the eight operators while "
          "re-evaluating everyone after the robot moves costs a small part of a tick's budget"),
      Table::integer(
          "random_nodes", 1, 100, [](auto& s) -> auto& { return s.random_nodes; },
          "most intermediate nodes of a random individual (not given in the thesis): about the turns of the shortest "
          "path across map 1"),
      Table::number(
          "weight_distance", 0, 1000, [](auto& s) -> auto& { return s.weight_distance; },
          "w_d of eq. 2.1: path length in map units is the unit every other term is weighed in"),
      Table::number(
          "weight_smoothness", 0, 1e6, [](auto& s) -> auto& { return s.weight_smoothness; },
          "w_s of eq. 2.1 (not given in the thesis): a right-angle turn next to a 10-unit segment costs about 1.6 "
          "units of length, so smoothness breaks ties between paths of about one length, as the robot turns in place"),
      Table::number(
          "weight_clearance", 0, 1e6, [](auto& s) -> auto& { return s.weight_clearance; },
          "w_c of eq. 2.1 (not given in the thesis): a path within tau/2 of an obstacle costs 64 units of length, so a "
          "detour of a few robot widths buys room from moving obstacles"),
      Table::number(
          "desired_clearance", 0, 100, [](auto& s) -> auto& { return s.desired_clearance; },
          "tau, the clearance in map units below which a segment is penalised (Xiao et al. 1997; value not given): one "
          "robot width, about 2.5 ticks of the fastest moving obstacle's travel"),
      Table::number(
          "clearance_steepness", 0, 1, [](auto& s) -> auto& { return s.clearance_steepness; },
          "a, per map unit, of the penalty e^{a(tau - g)} - 1 (Xiao et al. 1997; value not given): the penalty is "
          "e - 1 at tau/2 and e^2 - 1 at contact"),
      Table::number(
          "fine_tune_radius", 0.01, 1000, [](auto& s) -> auto& { return s.fine_tune_radius; },
          "half-side in map units of mutate_1's moves (not given in the thesis): tau, the local clearance a path is "
          "asked to keep"),
      Table::number(
          "large_move_radius", 1, 10000, [](auto& s) -> auto& { return s.large_move_radius; },
          "half-side in map units of mutate_2's moves (not given in the thesis): about a room of map 1, large "
          "against mutate_1's"),
      Table::number(
          "repair_margin", 0.01, 1000, [](auto& s) -> auto& { return s.repair_margin; },
          "map units by which repair passes outside the obstacle's corners (not given in the thesis): the robot's "
          "half-size, more than a tick of the fastest moving obstacle's travel (4.1 units)"),
      Table::integer(
          "adaptation_period", 1, 1e6, [](auto& s) -> auto& { return s.adaptation_period; },
          "operator applications between updates of the operator probabilities (not given in the thesis): enough to "
          "measure success ratios of a few percent"),
      Table::number(
          "adaptation_rate", 0, 1, [](auto& s) -> auto& { return s.adaptation_rate; },
          "share of the way each probability moves to the success ratios at an update (not given in the thesis): "
          "half, so one unlucky window does not undo the earlier ones"),
      Table::number(
          "probability_floor", 0, 0.125, [](auto& s) -> auto& { return s.probability_floor; },
          "least probability of any operator (not given in the thesis): a sixth of the even 1/8, so an operator "
          "useless now is still tried when the world changes"),
      Table::integer(
          "memory_size", 0, 100, [](auto& s) -> auto& { return s.memory_size; },
          "good ancestors each individual remembers (Trojanowski et al. 1997); 0, no memory, as the thesis reports "
          "only a small gain from it"),
      Table::integer(
          "patience", 1, 1e6, [](auto& s) -> auto& { return s.patience; },
          "generations without a gain after which a feasible population rests until the world comes nearer to the "
          "path followed: about what delete and smooth need to settle a path of a few tens of nodes"),
  };
}

}  // namespace replan::planners
