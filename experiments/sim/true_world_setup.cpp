#include "experiments/sim/true_world_setup.h"

#include <exception>
#include <map>
#include <optional>
#include <tuple>

#include "experiments/scenario/moving_positions_reader.h"
#include "experiments/scenario/scenario_error.h"
#include "experiments/sim/moving_obstacle_starts.h"
#include "geometry/base/number_text.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"

namespace replan::experiments {
namespace {

// Keeps the world's stream apart from the planner's (simulation.cpp).
constexpr std::uint64_t world_stream = 1;

// What load_true_map reads of a scenario.
using MapSource = std::tuple<std::filesystem::path, std::optional<double>, Environment>;

MapSource map_source(const Scenario& scenario) {
  return {scenario.map, scenario.robot_half_size, scenario.environment};
}

// What a SharedWorldFiles holds.
struct SharedFiles {
  std::map<MapSource, geometry::Map> maps;
  // By the map, the half-size of the square checked and whether hidden obstacles count.
  std::map<std::tuple<MapSource, double, geometry::HiddenObstacles>, geometry::CollisionChecker> checkers;
  std::map<std::filesystem::path, std::vector<MovingObstaclePosition>> positions;
};

SharedFiles& shared() {
  static SharedFiles files;
  return files;
}

std::vector<MovingObstaclePosition> moving_positions(const std::filesystem::path& file) {
  const auto found = shared().positions.find(file);
  if (found != shared().positions.end()) return found->second;
  return read_moving_positions(file);
}

geometry::Map read_true_map(const Scenario& scenario) {
  if (scenario.map.empty()) throw ScenarioError(scenario.source.string(), 0, "names no map (the key 'map')");
  geometry::MapReadOptions options;
  options.robot_half_size = scenario.robot_half_size;
  geometry::Map map = geometry::read_map(scenario.map, options);
  if (!map.start || !map.goal) {
    throw ScenarioError(scenario.source.string(), 0, "map " + scenario.map.string() + " gives no start or goal");
  }
  if (scenario.environment == Environment::unknown) {
    for (geometry::Obstacle& obstacle : map.obstacles) obstacle.kind = geometry::ObstacleKind::hidden;
  }
  const auto true_world = geometry::make_collision_checker(map, geometry::HiddenObstacles::included);
  if (!true_world.is_free(*map.start)) {
    throw ScenarioError(scenario.source.string(), 0,
                        "the start (" + number_text(map.start->x) + ", " + number_text(map.start->y) +
                            ") puts the robot in collision in " + scenario.map.string() +
                            ": inside or touching an obstacle, or outside the bounds");
  }
  return map;
}

// Squares of `half_size` checked among `map`'s obstacles.
geometry::CollisionChecker build_collision_checker(const geometry::Map& map, double half_size,
                                                   geometry::HiddenObstacles hidden) {
  geometry::Map sized = map;
  sized.robot_half_size = half_size;
  return geometry::make_collision_checker(sized, hidden);
}

// The checkers a run of the scenario builds: the robot's in the true world and before it
// senses anything, and the moving obstacles' squares' in the true world.
void share_checkers(const Scenario& scenario) {
  const MapSource source = map_source(scenario);
  const geometry::Map& map = shared().maps.at(source);
  std::vector<std::pair<double, geometry::HiddenObstacles>> wanted{
      {map.robot_half_size, geometry::HiddenObstacles::included},
      {map.robot_half_size, geometry::HiddenObstacles::excluded}};
  if (scenario.moving.count > 0) {
    wanted.emplace_back(scenario.moving.half_size, geometry::HiddenObstacles::included);
    if (scenario.moving.positions) {
      for (const auto& position : shared().positions.at(*scenario.moving.positions)) {
        wanted.emplace_back(position.half_size, geometry::HiddenObstacles::included);
      }
    }
  }
  for (const auto& [half_size, hidden] : wanted) {
    if (shared().checkers.contains({source, half_size, hidden})) continue;
    shared().checkers.emplace(std::tuple{source, half_size, hidden}, build_collision_checker(map, half_size, hidden));
  }
}

}  // namespace

geometry::Map load_true_map(const Scenario& scenario) {
  const auto found = shared().maps.find(map_source(scenario));
  if (found != shared().maps.end()) return found->second;
  return read_true_map(scenario);
}

geometry::CollisionChecker load_collision_checker(const geometry::Map& map, double half_size,
                                                  geometry::HiddenObstacles hidden) {
  for (const auto& [source, shared_map] : shared().maps) {
    if (shared_map.bounds != map.bounds || shared_map.obstacles != map.obstacles) continue;
    const auto found = shared().checkers.find({source, half_size, hidden});
    if (found != shared().checkers.end()) return found->second;
  }
  return build_collision_checker(map, half_size, hidden);
}

SharedWorldFiles::SharedWorldFiles(const std::vector<const Scenario*>& scenarios) {
  shared() = {};
  for (const Scenario* scenario : scenarios) {
    try {
      if (!shared().maps.contains(map_source(*scenario))) {
        shared().maps.emplace(map_source(*scenario), read_true_map(*scenario));
      }
      const std::optional<std::filesystem::path>& positions = scenario->moving.positions;
      if (positions && !shared().positions.contains(*positions)) {
        shared().positions.emplace(*positions, read_moving_positions(*positions));
      }
      share_checkers(*scenario);
    } catch (const std::exception&) {
      // Left to the runs, which report it in their rows.
    }
  }
}

SharedWorldFiles::~SharedWorldFiles() { shared() = {}; }

Random world_random(const Scenario& scenario, int run) {
  return Random::stream({scenario.seed, static_cast<std::uint64_t>(run), world_stream});
}

std::vector<Square> moving_starts(const Scenario& scenario, const geometry::Map& map, Random& random) {
  if (scenario.moving.count == 0) return {};
  std::vector<Square> given;
  StartPlacement placement;
  if (scenario.moving.positions) {
    for (const auto& position : moving_positions(*scenario.moving.positions)) {
      given.push_back({position.centre, position.half_size});
      placement.given_origins.push_back(scenario.moving.positions->string() + ":" + std::to_string(position.line));
    }
  }
  placement.count = static_cast<std::size_t>(scenario.moving.count);
  placement.half_size = scenario.moving.half_size;
  placement.robot = {*map.start, map.robot_half_size};
  // Half a second of the fastest obstacle's travel: no run starts with a
  // collision forced.
  placement.robot_clearance = 0.5 * max_moving_speed(scenario);
  return complete_starts(map, std::move(given), placement, random);
}

}  // namespace replan::experiments
