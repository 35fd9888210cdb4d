// What a user's OMPL set-up returns on a MovingAI random grid: the discrete motion
// validator at OMPL's default resolution (1 % of the space's extent, 0.9 cells here)
// checks states along a motion, not the motion, so it lets paths cut the corners of
// blocked cells. Every path is re-checked by the exact oracle; the certified validator
// never returns one that crosses.
#include <catch2/catch.hpp>

#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "geometry/maps/movingai_map_reader.h"
#include "planners/catalogue/planner_catalogue.h"
#include "support/exact_oracle.h"
#include "support/fixed_problem.h"

namespace {

struct Outcome {
  int found = 0;
  int crossing = 0;
};

Outcome plan_on_random_grid(double motion_validation, int seeds) {
  const std::string folder = std::string(REPLAN_SOURCE_DIR) + "/data/maps/";
  const replan::geometry::Map map = replan::geometry::read_map(folder + "random64-20.map");
  const auto problem = replan::geometry::read_movingai_scenarios(folder + "random64-20.map.scen").back();
  const replan::testing::ExactWorld oracle(map, true);
  const replan::planners::WorldChanges none;
  Outcome outcome;
  for (int seed = 0; seed < seeds; ++seed) {
    const auto known = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
    const replan::planners::PlanningContext context{problem.start, problem.goal, known, none, 0};
    replan::geometry::LookupCounter lookups;
    const auto planner =
        replan::testing::make_planner(*replan::planners::find_planner("ompl:RRTConnect"), lookups,
                                      static_cast<std::uint64_t>(seed), {{"motion_validation", motion_validation}});
    if (!replan::testing::plan_until_path(*planner, context, lookups, 200, 20000)) continue;
    ++outcome.found;
    const auto& waypoints = planner->path().waypoints();
    for (std::size_t i = 1; i < waypoints.size(); ++i) {
      if (!oracle.is_free({waypoints[i - 1], waypoints[i]})) {
        ++outcome.crossing;
        break;
      }
    }
  }
  return outcome;
}

}  // namespace

TEST_CASE("OMPL's default motion validator returns paths through obstacles; certified never", "[ompl][oracle]") {
  const Outcome ompl_default = plan_on_random_grid(1, 20);
  CHECK(ompl_default.found >= 15);
  CHECK(ompl_default.crossing >= 1);
  const Outcome certified = plan_on_random_grid(0, 20);
  CHECK(certified.found >= 15);
  CHECK(certified.crossing == 0);
}
