#include "experiments/scenario/scenario_checks.h"

#include <string>

#include "experiments/scenario/free_space_connectivity.h"
#include "geometry/base/file_error.h"
#include "geometry/base/number_text.h"
#include "geometry/maps/map_reader.h"

namespace replan::experiments {

namespace {

std::string point_text(geometry::Point p) { return "(" + number_text(p.x) + ", " + number_text(p.y) + ")"; }

bool within(const geometry::Box& inner, const geometry::Box& outer) {
  return outer.min.x <= inner.min.x && inner.max.x <= outer.max.x && outer.min.y <= inner.min.y &&
         inner.max.y <= outer.max.y;
}

SanityReport check_map(const Scenario& scenario, const geometry::Map& map) {
  const std::string map_name = scenario.map.string();
  SanityReport report;
  for (const geometry::Obstacle& obstacle : map.obstacles) {
    if (!within(obstacle.box, map.bounds)) {
      report.refusal = ScenarioConflict{{"map"},
                                        map_name + ": rectangle " + std::to_string(obstacle.id) + " from " +
                                            point_text(obstacle.box.min) + " to " + point_text(obstacle.box.max) +
                                            " reaches outside the map's bounds " + point_text(map.bounds.min) + " to " +
                                            point_text(map.bounds.max)};
      return report;
    }
  }
  if (!map.start || !map.goal || !centre_is_free(map, *map.start) || !centre_is_free(map, *map.goal)) return report;
  if (!free_space_connects(map, *map.start, *map.goal)) {
    report.warnings.push_back({{"map", "robot_half_size"},
                               map_name + ": the goal " + point_text(*map.goal) + " cannot be reached from the start " +
                                   point_text(*map.start) + " by a robot of half-size " +
                                   number_text(map.robot_half_size) +
                                   ": the rectangles wall it off, so every run fails at the cutoff"});
  }
  return report;
}

}  // namespace

SanityReport check_scenario_sanity(const Scenario& scenario) {
  if (scenario.environment == Environment::dynamic && scenario.moving.count == 0) {
    SanityReport report;
    report.refusal = ScenarioConflict{{"environment", "moving.count"},
                                      "environment is \"dynamic\" but moving.count is 0: set the number of moving "
                                      "obstacles, or use environment = \"static\""};
    return report;
  }
  if (scenario.map.empty()) return {};
  geometry::MapReadOptions options;
  options.robot_half_size = scenario.robot_half_size;
  geometry::Map map;
  try {
    map = geometry::read_map(scenario.map, options);
  } catch (const FileError&) {
    return {};  // a bad map is the run's to report, as a row with its error
  }
  return check_map(scenario, map);
}

}  // namespace replan::experiments
