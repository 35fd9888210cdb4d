#include "planners/ret/ret.h"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "experiments/sim/simulation.h"
#include "support/dynamic_office.h"
#include "support/fixed_problem.h"
#include "support/planner_harness.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;
using namespace replan::testing;

namespace {

std::unique_ptr<Ret> ret_with_defaults(LookupCounter& lookups, std::uint64_t seed) {
  return planner_as<Ret>(replan::planners::make_planner(ret_description(), Random::stream({0x4e7, seed}), lookups));
}

// A 300 x 200 map split by a wall at x in [145, 155] whose one gap leaves the robot (half-size
// 5) a passage 4 units wide around y = 100; the start and the goal sit low on either side.
constexpr Point gap_centre{150, 100};
constexpr Point gap_start{30, 170};
constexpr Point gap_goal{270, 170};

CollisionChecker wall_with_gap() {
  CollisionChecker known(Box{{0, 0}, {300, 200}}, 5);
  known.add_static({0, {{145, 0}, {155, 93}}});
  known.add_static({1, {{145, 107}, {155, 200}}});
  return known;
}

// Individuals of both populations within 40 units of the gap.
int count_near_gap(const std::vector<BiasPopulation>& populations) {
  int near = 0;
  for (const BiasPopulation& population : populations) {
    for (const SamplingBias& bias : population.individuals()) {
      near += std::hypot(bias.configuration.x - gap_centre.x, bias.configuration.y - gap_centre.y) < 40;
    }
  }
  return near;
}

bool within_square(Point point, Point centre, double half_side) {
  return std::abs(point.x - centre.x) <= half_side && std::abs(point.y - centre.y) <= half_side;
}

}  // namespace

TEST_CASE("a generation keeps the fittest half and replaces the rest with mutated copies", "[ret]") {
  const CollisionChecker known(Box{{0, 0}, {100, 100}}, 0);
  Random random(11);
  const PopulationSettings settings{6, 0.5, 5};
  BiasPopulation population(settings, known, random);
  REQUIRE(population.elite_count() == 3);
  const std::vector<SamplingBias> initial = population.individuals();

  SECTION("every individual grew something") {
    for (const double fitness : {3.0, 9.0, 1.0, 7.0, 0.5, 5.0}) {
      population.next(known, random);
      population.reward(fitness);
    }
    CHECK(population.generation() == 0);
    // Asking past the last individual breeds the next generation and starts it.
    const Point first = population.next(known, random);
    CHECK(population.generation() == 1);
    const auto& bred = population.individuals();
    // The elite, the fittest first (9, 7, 5), unchanged.
    CHECK(bred[0].configuration == initial[1].configuration);
    CHECK(bred[1].configuration == initial[3].configuration);
    CHECK(bred[2].configuration == initial[5].configuration);
    CHECK(first == initial[1].configuration);
    // Each other place holds a copy of one elite, moved at most the mutation scale.
    for (std::size_t i = 0; i < 3; ++i) {
      const Point parent = bred[i].configuration;
      const Point child = bred[3 + i].configuration;
      CHECK(within_square(child, parent, settings.mutation_scale));
      CHECK(child != parent);
      CHECK(bred[3 + i].fitness == 0);
    }
  }

  SECTION("what grew nothing is neither kept nor copied") {
    for (const double fitness : {0.0, 0.0, 0.0, 0.0, 0.0, 4.0}) {
      population.next(known, random);
      population.reward(fitness);
    }
    population.next(known, random);
    const auto& bred = population.individuals();
    CHECK(bred[0].configuration == initial[5].configuration);
    CHECK(within_square(bred[3].configuration, bred[0].configuration, settings.mutation_scale));
    // The other places are drawn afresh over the map.
    for (const std::size_t i : {1, 2, 4, 5}) {
      for (const SamplingBias& old : initial) CHECK(bred[i].configuration != old.configuration);
    }
  }
}

TEST_CASE("a kd-tree insertion beyond every node keeps to that side at every split", "[ret]") {
  BranchCountingKdTree tree;
  for (int x = 0; x < 8; ++x) {
    for (int y = 0; y < 8; ++y) tree.insert({10.0 * x, 10.0 * y});
  }
  const BranchCounts far_corner = tree.insert({1000, 1000});
  CHECK(far_corner.lower == std::array<int, 2>{0, 0});
  // A balanced tree of 64 nodes is at least 6 levels deep.
  CHECK(far_corner.upper[0] + far_corner.upper[1] >= 6);
  const BranchCounts low_x_high_y = tree.insert({-1000, 1000});
  CHECK(low_x_high_y.upper[0] == 0);
  CHECK(low_x_high_y.lower[1] == 0);
  CHECK(tree.size() == 66);
}

TEST_CASE("ret finds certified paths on both thesis maps", "[ret]") {
  for (const std::string map : {"data/maps/office.rmap", "data/maps/800.rmap"}) {
    const auto result = replan::testing::plan_on_static_map(ret_description(), map, 100);
    INFO(map);
    CHECK(result.uncertified == 0);
    CHECK(result.certified >= 97);
  }
}

TEST_CASE("behind a wall with one gap the evolved biases gather near the gap", "[ret]") {
  const CollisionChecker known = wall_with_gap();
  const WorldChanges no_changes;
  const PlanningContext context{gap_start, gap_goal, known, no_changes, 0};
  int near_initially = 0, near_evolved = 0, individuals = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    LookupCounter lookups;
    const auto planner = ret_with_defaults(lookups, seed);
    // No work: the populations are drawn, nothing is tried.
    planner->plan(context, Budget::of_work(0, known, lookups));
    REQUIRE(planner->populations().size() == 2);
    near_initially += count_near_gap(planner->populations());
    REQUIRE(plan_until_path(*planner, context, lookups));
    near_evolved += count_near_gap(planner->populations());
    for (const BiasPopulation& population : planner->populations()) individuals += population.individuals().size();
  }
  const double initial_share = static_cast<double>(near_initially) / individuals;
  const double evolved_share = static_cast<double>(near_evolved) / individuals;
  INFO("share within 40 units of the gap: initially " << initial_share << ", when the path is found " << evolved_share);
  CHECK(evolved_share >= 1.25 * initial_share);
}

TEST_CASE("a blocked path starts a new search that carries the evolved populations on", "[ret]") {
  CollisionChecker known = wall_with_gap();
  const WorldChanges no_changes;
  const PlanningContext context{gap_start, gap_goal, known, no_changes, 0};
  LookupCounter lookups;
  const auto planner = ret_with_defaults(lookups, 3);
  REQUIRE(plan_until_path(*planner, context, lookups));
  CHECK(planner->restarts() == 1);
  const std::size_t generations = planner->populations()[0].generation();
  REQUIRE(generations > 0);
  // A small obstacle on the middle of the path's first leg, well away from the start and
  // the gap, so that the path is blocked and a way remains.
  const Point leg_end = planner->path().waypoints()[1];
  const Point middle{(gap_start.x + leg_end.x) / 2, (gap_start.y + leg_end.y) / 2};
  REQUIRE(std::hypot(middle.x - gap_start.x, middle.y - gap_start.y) > 10);
  REQUIRE(std::hypot(middle.x - gap_centre.x, middle.y - gap_centre.y) > 20);
  known.add_static({2, {{middle.x - 1, middle.y - 1}, {middle.x + 1, middle.y + 1}}});
  // A few iterations of the new search: populations drawn afresh would still be in their
  // first generation.
  planner->plan(context, Budget::of_work(50, known, lookups));
  CHECK(planner->restarts() == 2);
  CHECK(planner->populations()[0].generation() >= generations);
  REQUIRE(plan_until_path(*planner, context, lookups));
  CHECK(planner->path().is_free(known));
}

TEST_CASE("ret reaches the goal among the thesis's moving obstacles", "[ret]") {
  const replan::experiments::Scenario scenario = replan::testing::dynamic_office(60);
  int reached = 0;
  for (int run = 0; run < 10; ++run)
    reached += replan::experiments::simulate_run(scenario, ret_description(), run).success;
  CHECK(reached >= 8);
}
