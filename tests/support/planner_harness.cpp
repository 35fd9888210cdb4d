#include "support/planner_harness.h"

#include <filesystem>

#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "support/exact_oracle.h"

namespace replan::testing {

HarnessResult plan_on_static_map(const planners::PlannerDescription& planner, const std::string& map_path, int runs,
                                 int ticks, double work_per_tick, const planners::ParameterValues& overrides) {
  const geometry::Map map = geometry::read_map(std::filesystem::path(REPLAN_SOURCE_DIR) / map_path);
  const ExactWorld oracle(map, true);
  HarnessResult result;
  for (int run = 0; run < runs; ++run) {
    const geometry::CollisionChecker known = geometry::make_collision_checker(map, geometry::HiddenObstacles::included);
    geometry::LookupCounter lookups;
    planners::PlannerSetup setup;
    setup.lookups = &lookups;
    setup.random = Random::stream({0x7e57, static_cast<std::uint64_t>(run)});
    for (const auto& declaration : planner.parameters) setup.parameters[declaration.name] = declaration.default_value;
    for (const auto& [name, value] : overrides) setup.parameters[name] = value;
    const auto planning = planner.make(std::move(setup));
    const planners::WorldChanges no_changes;
    const planners::PlanningContext context{*map.start, *map.goal, known, no_changes, 0};
    ++result.runs;
    for (int tick = 0; tick < ticks; ++tick) {
      planning->plan(context, planners::Budget::of_work(work_per_tick, known, lookups));
      const planners::Path& path = planning->path();
      if (path.size() < 2 || path.front() != *map.start || path.back() != *map.goal) continue;
      bool free = true;
      for (std::size_t i = 1; i < path.size(); ++i) {
        free = free && oracle.is_free({path.waypoints()[i - 1], path.waypoints()[i]});
      }
      ++(free ? result.certified : result.uncertified);
      break;
    }
  }
  return result;
}

}  // namespace replan::testing
