#include "planners/epn/epn_population.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <numeric>

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;

namespace {

EpnWeights length_only() {
  EpnWeights weights;
  weights.distance = 1;
  return weights;
}

double total(const OperatorProbabilities& probabilities) {
  double sum = 0;
  for (const EpnOperator op : epn_operators) sum += probabilities.of(op);
  return sum;
}

}  // namespace

TEST_CASE("operator probabilities start random, above the floor, summing to one", "[epn]") {
  const EpnAdaptation adaptation;
  Random first_stream(1), second_stream(2);
  const OperatorProbabilities first(adaptation, first_stream);
  const OperatorProbabilities second(adaptation, second_stream);
  CHECK(total(first) == Approx(1));
  CHECK(total(second) == Approx(1));
  bool differ = false;
  for (const EpnOperator op : epn_operators) {
    CHECK(first.of(op) >= adaptation.floor);
    differ = differ || first.of(op) != second.of(op);
  }
  CHECK(differ);
}

TEST_CASE("operator probabilities follow the success ratios", "[epn]") {
  EpnAdaptation adaptation;
  adaptation.period = 16;
  Random random(3);
  OperatorProbabilities probabilities(adaptation, random);
  for (int window = 0; window < 10; ++window) {
    for (const EpnOperator op : epn_operators) {
      probabilities.record(op, op == EpnOperator::smooth);
      probabilities.record(op, op == EpnOperator::smooth);
    }
  }
  for (const EpnOperator op : epn_operators) {
    if (op != EpnOperator::smooth) CHECK(probabilities.of(op) == Approx(adaptation.floor).margin(0.01));
  }
  CHECK(probabilities.of(EpnOperator::smooth) > 0.8);
  CHECK(total(probabilities) == Approx(1));
}

// A point robot between a start and a goal that a block nine tenths of the map tall
// separates. The straight individuals cross it once, the least an unfeasible path can;
// offspring crossing it more are worse than the worst individual and dropped, and no single
// new node sees both ends. Getting around takes nodes beyond the block's ends, which only
// repair puts there; the other operators' offspring have no evaluation leading them there.
// Repaired paths pass 0.01 from the corners, so no move, cut or deletion shortens them
// unless it lands within 0.01 of a corner.
TEST_CASE("operator probabilities move towards the only operator that can succeed", "[epn]") {
  CollisionChecker known(Box{{0, 0}, {1000, 1000}}, 0);
  known.add_static(Obstacle{0, Box{{400, 50}, {600, 950}}});
  const EpnEvaluator evaluator(known, length_only());
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    EpnPopulationSettings settings;
    settings.size = 20;
    settings.operators.repair_margin = 0.01;
    settings.adaptation.period = 10;
    Random random(seed);
    EpnPopulation population(settings, random);
    for (std::size_t i = 0; i < settings.size; ++i) {
      EpnPath straight({{300, 500}, {700, 500}});
      straight.evaluate(evaluator);
      population.add(std::move(straight));
    }
    std::array<double, replan::planners::epn_operator_count> start{};
    for (const EpnOperator op : epn_operators) start[static_cast<std::size_t>(op)] = population.probabilities().of(op);

    int repaired = 0, other_successes = 0;
    for (int generation = 0; generation < 300; ++generation) {
      const auto result = population.generation(evaluator, random);
      REQUIRE(result);
      if (!result->success) continue;
      ++(result->op == EpnOperator::repair ? repaired : other_successes);
    }
    INFO("seed " << seed);
    CHECK(repaired > 0);
    CHECK(other_successes == 0);
    CHECK(population.probabilities().of(EpnOperator::repair) > start[static_cast<std::size_t>(EpnOperator::repair)]);
    for (const EpnOperator op : epn_operators) {
      if (op != EpnOperator::repair) {
        CHECK(population.probabilities().of(op) <= start[static_cast<std::size_t>(op)] + 1e-12);
      }
    }
    CHECK(population.individuals()[population.best()].path.feasible());
  }
}

TEST_CASE("an offspring replaces the worst individual", "[epn]") {
  const CollisionChecker known(Box{{0, 0}, {100, 100}}, 0);
  const EpnEvaluator evaluator(known, length_only());
  EpnPopulationSettings settings;
  settings.size = 2;
  Random random(4);
  EpnPopulation population(settings, random);
  for (const std::vector<Point>& points :
       {std::vector<Point>{{10, 10}, {50, 90}, {90, 10}}, std::vector<Point>{{10, 10}, {50, 20}, {90, 10}},
        std::vector<Point>{{10, 10}, {50, 50}, {90, 10}}}) {
    EpnPath path(points);
    path.evaluate(evaluator);
    population.add(std::move(path));
  }
  REQUIRE(population.size() == 2);
  CHECK(population.individuals()[0].path.point(1) == Point{50, 50});  // in place of the longest
  CHECK(population.individuals()[1].path.point(1) == Point{50, 20});
  CHECK(population.best() == 1);
}

// Truth by scanning the population: the best is the first index among the equally best,
// the one replaced the first among the equally worst. Lengths of 10, 20 or 30 and walls
// crossed once or twice give many ties.
TEST_CASE("the best and the worst are the first of the equally best and worst", "[epn]") {
  CollisionChecker known(Box{{0, 0}, {100, 100}}, 0);
  known.add_static(Obstacle{0, Box{{50, 60}, {51, 95}}});
  known.add_static(Obstacle{1, Box{{70, 60}, {71, 95}}});
  const EpnEvaluator evaluator(known, length_only());
  const auto random_path = [&](Random& random) {
    const double length = 10.0 * static_cast<double>(1 + random.below(3));
    const double y = random.chance(0.5) ? 30 : 80;  // below the walls, or through them
    const double x = random.chance(0.5) ? 40 : 60;  // through one wall or two
    EpnPath path({{x, y}, {x + length, y}});
    path.evaluate(evaluator);
    return path;
  };
  const auto first_of = [](const EpnPopulation& population, bool best) {
    const auto& individuals = population.individuals();
    std::size_t found = 0;
    for (std::size_t i = 1; i < individuals.size(); ++i) {
      const EpnPath& candidate = individuals[i].path;
      const EpnPath& so_far = individuals[found].path;
      if (best ? is_better(candidate, so_far) : is_better(so_far, candidate)) found = i;
    }
    return found;
  };
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    EpnPopulationSettings settings;
    settings.size = 8;
    Random random(seed);
    EpnPopulation population(settings, random);
    for (std::size_t i = 0; i < settings.size; ++i) population.add(random_path(random));
    for (int step = 0; step < 40; ++step) {
      const EpnPopulation& view = population;
      CHECK(population.best() == first_of(view, true));
      const std::size_t worst = first_of(view, false);
      EpnPath added = random_path(random);
      const std::vector<Point> points = added.points();
      population.add(std::move(added));
      CHECK(view.individuals()[worst].path.points() == points);
      // Edits in place: the ranking is made afresh.
      if (step % 10 == 9) population.individuals();
    }
  }
}

TEST_CASE("with memory, an individual a change made unfeasible takes back its good ancestor", "[epn]") {
  CollisionChecker known(Box{{0, 0}, {100, 100}}, 0);
  const EpnEvaluator evaluator(known, length_only());
  EpnPopulationSettings settings;
  settings.size = 6;
  settings.memory_size = 3;
  Random random(5);
  EpnPopulation population(settings, random);
  for (std::size_t i = 0; i < settings.size; ++i) {
    EpnPath path({{10, 50}, {50, 20.0 + 10.0 * static_cast<double>(i)}, {90, 50}});
    path.evaluate(evaluator);
    population.add(std::move(path));
  }
  for (int generation = 0; generation < 200; ++generation) population.generation(evaluator, random);
  for (const auto& individual : population.individuals()) {
    CHECK(individual.memory.size() <= settings.memory_size);
    for (const EpnPath& ancestor : individual.memory) CHECK(ancestor.feasible());
  }

  // An individual with a remembered detour meets a new obstacle on its straight path.
  auto& individual = population.individuals()[0];
  individual.path = EpnPath({{10, 50}, {90, 50}});
  individual.path.evaluate(evaluator);
  EpnPath detour({{10, 50}, {50, 90}, {90, 50}});
  detour.evaluate(evaluator);
  individual.memory = {detour};
  known.set_moving(7, Box{{45, 45}, {55, 55}});
  individual.path.forget_all();
  population.evaluate(evaluator);
  CHECK(individual.path.points() == detour.points());
  CHECK(individual.path.feasible());
  REQUIRE(individual.memory.size() == 1);
  CHECK_FALSE(individual.memory.front().feasible());
}

// Truth by scanning the population before each generation with can_apply: the operator
// drawn suits some individual, while offspring replace individuals and, now and then,
// every individual is edited in place into a path of another kind.
TEST_CASE("a generation draws only an operator that some individual suits", "[epn]") {
  CollisionChecker known(Box{{0, 0}, {100, 100}}, 0);
  known.add_static(Obstacle{0, Box{{45, 0}, {55, 60}}});
  const EpnEvaluator evaluator(known, length_only());
  const auto random_path = [&](Random& random, bool through_wall) {
    const double y = through_wall ? 30 : 80;
    std::vector<Point> points{{10, y}};
    const std::size_t intermediate = random.below(3);
    for (std::size_t k = 0; k < intermediate; ++k) points.push_back({20.0 + 20.0 * static_cast<double>(k), y});
    points.push_back({90, y});
    EpnPath path(points);
    path.evaluate(evaluator);
    return path;
  };
  const auto suited_by_some = [](const EpnPopulation& population, EpnOperator op) {
    return std::any_of(population.individuals().begin(), population.individuals().end(),
                       [op](const EpnIndividual& individual) { return can_apply(op, individual.path); });
  };
  std::array<int, replan::planners::epn_operator_count> drawn{};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    EpnPopulationSettings settings;
    settings.size = 6;
    Random random(seed);
    EpnPopulation population(settings, random);
    for (std::size_t i = 0; i < settings.size; ++i) population.add(random_path(random, random.chance(0.5)));
    for (int generation = 0; generation < 60; ++generation) {
      if (generation % 20 == 19) {
        // All of one kind, edited in place.
        const bool through_wall = random.chance(0.5);
        for (EpnIndividual& individual : population.individuals()) individual.path = random_path(random, through_wall);
      }
      const EpnPopulation& view = population;
      std::array<bool, replan::planners::epn_operator_count> usable{};
      for (const EpnOperator op : epn_operators) usable[static_cast<std::size_t>(op)] = suited_by_some(view, op);
      const auto result = population.generation(evaluator, random);
      REQUIRE(result);
      INFO("seed " << seed << ", generation " << generation << ", " << to_string(result->op));
      CHECK(usable[static_cast<std::size_t>(result->op)]);
      ++drawn[static_cast<std::size_t>(result->op)];
    }
  }
  // Every operator was drawn: the population held paths of each kind.
  for (const EpnOperator op : epn_operators) CHECK(drawn[static_cast<std::size_t>(op)] > 0);
}
