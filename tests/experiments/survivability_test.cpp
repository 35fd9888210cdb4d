#include "experiments/sim/survivability.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "experiments/report/survivability_report.h"
#include "experiments/scenario/scenario_reader.h"
#include "experiments/sim/true_world_setup.h"
#include "experiments/sim/world.h"

using replan::experiments::ScenarioSurvival;
using replan::experiments::Survival;

namespace {

// The gap between the robot's square at `place` and a moving square centred at `centre`
// along the axis that separates them most (<= 0: they touch or overlap).
double gap(replan::geometry::Point place, replan::geometry::Point centre, double half_sizes) {
  return std::max(std::abs(place.x - centre.x), std::abs(place.y - centre.y)) - half_sizes;
}

}  // namespace

TEST_CASE("survivability: each place's first touch, recomputed from tick-end positions", "[survivability]") {
  using namespace replan::experiments;
  const Scenario scenario =
      read_scenarios(std::filesystem::path(REPLAN_SOURCE_DIR) / "data/scenarios/dynamic-map1.toml").front();
  const SurvivalOptions options{2, 6, 20};
  const std::vector<Survival> places = survival_of(scenario, options);
  REQUIRE(places.size() == 12);

  std::size_t touched = 0;
  for (int run = 0; run < options.runs; ++run) {
    // The run's obstacle motion, from scratch, sampled at the ends of ticks.
    replan::geometry::Map map = load_true_map(scenario);
    replan::Random stream = world_random(scenario, run);
    std::vector<Square> starts = moving_starts(scenario, map, stream);
    World world(scenario, map, std::move(starts), stream);
    const double half_sizes = map.robot_half_size + world.moving_half_size();
    const RobotMotion still = drive({world.robot()}, 1);
    std::vector<std::vector<replan::geometry::Point>> centres;  // by tick, then obstacle
    while (world.now() <= options.horizon_seconds + scenario.tick_seconds) {
      centres.emplace_back();
      for (std::size_t m = 0; m < world.moving_count(); ++m) centres.back().push_back(world.moving_centre(m));
      world.advance(still);
    }
    for (const Survival& place : places) {
      if (place.run != run) continue;
      // Apart at every tick end before the touch (all of them when never touched).
      const double until = place.touched_seconds.value_or(options.horizon_seconds);
      for (std::size_t tick = 0; static_cast<double>(tick) * scenario.tick_seconds < until; ++tick) {
        for (const replan::geometry::Point centre : centres[tick]) CHECK(gap(place.place, centre, half_sizes) > 0);
      }
      if (!place.touched_seconds) continue;
      ++touched;
      // At the touch some obstacle, moving straight within its tick, just touches the robot
      // (or already overlaps it at time 0).
      const double ticks = *place.touched_seconds / scenario.tick_seconds;
      const auto tick = static_cast<std::size_t>(std::floor(ticks));
      const double fraction = ticks - static_cast<double>(tick);
      double closest = INFINITY;
      for (std::size_t m = 0; m < centres[tick].size(); ++m) {
        const replan::geometry::Point from = centres[tick][m], to = centres[tick + 1][m];
        const replan::geometry::Point at{from.x + fraction * (to.x - from.x), from.y + fraction * (to.y - from.y)};
        closest = std::min(closest, gap(place.place, at, half_sizes));
      }
      CHECK(closest < 1e-6);
      if (*place.touched_seconds > 0) CHECK(closest > -1e-6);
    }
  }
  CHECK(touched > 0);  // the check above has something to check
}

TEST_CASE("survivability: the touched share and the median, untouched places counting as longest", "[survivability]") {
  const auto survival_of_times = [](std::vector<std::optional<double>> times) {
    ScenarioSurvival survival{"hand-made", {}};
    for (const auto& time : times) survival.places.push_back(Survival{0, {0, 0}, time});
    return survival;
  };
  const ScenarioSurvival odd = survival_of_times({3, 1, std::nullopt, 2, std::nullopt});
  CHECK(odd.touched_share() == Approx(0.6));
  CHECK(odd.median_seconds() == 3);  // 1 2 [3] inf inf
  const ScenarioSurvival even = survival_of_times({4, 1, 2, std::nullopt});
  CHECK(even.median_seconds() == 3);  // (2 + 4) / 2
  const ScenarioSurvival half = survival_of_times({1, 2, std::nullopt, std::nullopt});
  CHECK_FALSE(half.median_seconds());  // the middle is an untouched place
  CHECK(half.touched_share() == 0.5);
}
