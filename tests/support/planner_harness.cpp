#include "support/planner_harness.h"

#include <filesystem>

#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "support/exact_oracle.h"
#include "support/fixed_problem.h"

namespace replan::testing {

HarnessResult plan_on_static_map(const planners::PlannerDescription& planner, const std::string& map_path, int runs,
                                 int ticks, double work_per_tick, const planners::ParameterValues& overrides) {
  const geometry::Map map = geometry::read_map(std::filesystem::path(REPLAN_SOURCE_DIR) / map_path);
  const ExactWorld oracle(map, true);
  HarnessResult result;
  for (int run = 0; run < runs; ++run) {
    const geometry::CollisionChecker known = geometry::make_collision_checker(map, geometry::HiddenObstacles::included);
    geometry::LookupCounter lookups;
    const auto planning =
        planners::make_planner(planner, Random::stream({0x7e57, static_cast<std::uint64_t>(run)}), lookups, overrides);
    const planners::WorldChanges no_changes;
    const planners::PlanningContext context{*map.start, *map.goal, known, no_changes, 0};
    ++result.runs;
    if (!plan_until_path(*planning, context, lookups, ticks, work_per_tick)) continue;
    const planners::Path& path = planning->path();
    bool free = true;
    for (std::size_t i = 1; i < path.size(); ++i) {
      free = free && oracle.is_free({path.waypoints()[i - 1], path.waypoints()[i]});
    }
    ++(free ? result.certified : result.uncertified);
  }
  return result;
}

}  // namespace replan::testing
