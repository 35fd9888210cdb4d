#include "experiments/sim/survivability.h"

#include "experiments/scenario/scenario_error.h"
#include "experiments/sim/true_world_setup.h"
#include "experiments/sim/world.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/exact/swept_contact.h"

namespace replan::experiments {
namespace {

// Keeps the places' stream apart from the world's and the planners' (simulation.cpp).
constexpr std::uint64_t places_stream = 3;
constexpr int draws_per_place = 1000;

std::vector<geometry::Point> free_places(const Scenario& scenario, const geometry::Map& map, int run,
                                         std::size_t count) {
  const geometry::CollisionChecker walls = geometry::make_collision_checker(map, geometry::HiddenObstacles::included);
  Random random = Random::stream({scenario.seed, static_cast<std::uint64_t>(run), places_stream});
  std::vector<geometry::Point> places;
  while (places.size() < count) {
    bool found = false;
    for (int draw = 0; draw < draws_per_place && !found; ++draw) {
      const geometry::Point place{random.uniform(map.bounds.min.x, map.bounds.max.x),
                                  random.uniform(map.bounds.min.y, map.bounds.max.y)};
      if (walls.is_free(place, geometry::ObstacleScope::static_only)) {
        places.push_back(place);
        found = true;
      }
    }
    if (!found) {
      throw ScenarioError(
          scenario.source.string(), 0,
          "the map leaves no free place for a robot of half-size " + std::to_string(map.robot_half_size));
    }
  }
  return places;
}

}  // namespace

std::vector<Survival> survival_of(const Scenario& scenario, const SurvivalOptions& options) {
  std::vector<Survival> survivals;
  for (int run = 0; run < options.runs; ++run) {
    geometry::Map map = load_true_map(scenario);
    Random world_stream = world_random(scenario, run);
    std::vector<Square> starts = moving_starts(scenario, map, world_stream);
    const double robot_half_size = map.robot_half_size;
    const std::vector<geometry::Point> places = free_places(scenario, map, run, options.places);
    World world(scenario, std::move(map), std::move(starts), world_stream);

    const std::size_t first = survivals.size();
    std::vector<std::size_t> alive;
    for (std::size_t i = 0; i < places.size(); ++i) {
      survivals.push_back({run, places[i], std::nullopt});
      // Touching at the start is a contact at time 0: the swept test of a still obstacle.
      bool touched = false;
      for (std::size_t m = 0; m < world.moving_count() && !touched; ++m) {
        touched =
            geometry::swept_contact({places[i], places[i]}, robot_half_size, world.moving_footprint(m)).has_value();
      }
      if (touched) {
        survivals.back().touched_seconds = 0;
      } else {
        alive.push_back(first + i);
      }
    }
    const RobotMotion standing_still = drive({world.robot()}, scenario.robot_speed * scenario.tick_seconds);
    while (!alive.empty() && world.now() < options.horizon_seconds) {
      const double tick_start = world.now();
      std::vector<geometry::Box> before(world.moving_count());
      for (std::size_t m = 0; m < world.moving_count(); ++m) before[m] = world.moving_footprint(m);
      world.advance(standing_still);
      const double tick = world.now() - tick_start;
      std::erase_if(alive, [&](std::size_t index) {
        Survival& survival = survivals[index];
        std::optional<double> earliest;
        for (std::size_t m = 0; m < world.moving_count(); ++m) {
          const geometry::MovingBox obstacle{before[m], world.moving_displacement_last_tick(m)};
          const auto hit = geometry::swept_contact({survival.place, survival.place}, robot_half_size, obstacle);
          if (hit && (!earliest || hit->parameter < *earliest)) earliest = hit->parameter;
        }
        if (!earliest) return false;
        const double touched = tick_start + *earliest * tick;
        if (touched <= options.horizon_seconds) survival.touched_seconds = touched;
        return true;
      });
    }
  }
  return survivals;
}

}  // namespace replan::experiments
