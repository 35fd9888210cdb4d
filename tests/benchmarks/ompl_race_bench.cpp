// The speed race: time to a first solution, the robot held at the start, for our
// RRT-Connect against OMPL's with (a) our certified motion validator, which compares the
// planners alone, and (b) OMPL's defaults, what a user would run. Each iteration plans
// with the next of 50 seeds; counters give the C.C. and N.N. per solution.
// `*_bucket_grid` runs ours on the bucket grid instead of the logarithmic method: the same
// answers and counts, another cost.
// Run: replan_bench --benchmark_filter=Race  (`replan bench` adds exact re-checks).
#include <benchmark/benchmark.h>

#include <string>

#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "geometry/maps/movingai_map_reader.h"
#include "planners/catalogue/make_planner.h"
#include "planners/catalogue/planner_catalogue.h"
#include "planners/core/parameter_check.h"

namespace {

using namespace replan;

struct Problem {
  geometry::Map map;
  geometry::Point start, goal;
};

const Problem& problem(const std::string& name) {
  static const Problem office = [] {
    geometry::Map map = geometry::read_map(REPLAN_SOURCE_DIR "/data/maps/office.rmap");
    return Problem{map, *map.start, *map.goal};
  }();
  static const Problem blobs = [] {
    geometry::Map map = geometry::read_map(REPLAN_SOURCE_DIR "/data/maps/800.rmap");
    return Problem{map, *map.start, *map.goal};
  }();
  static const Problem grid = [] {
    const auto longest = geometry::read_movingai_scenarios(REPLAN_SOURCE_DIR "/data/maps/random64-20.map.scen").back();
    return Problem{geometry::read_map(REPLAN_SOURCE_DIR "/data/maps/random64-20.map"), longest.start, longest.goal};
  }();
  return name == "office" ? office : name == "800" ? blobs : grid;
}

void Race(benchmark::State& state, const std::string& map, const std::string& planner_name, double validation,
          geometry::NearestNeighborsKind kind = geometry::NearestNeighborsKind::logarithmic) {
  const Problem& race = problem(map);
  const planners::PlannerDescription& planner = *planners::find_planner(planner_name);
  const planners::WorldChanges none;
  std::uint64_t seed = 0, checks = 0, lookups_total = 0, solved = 0;
  // Built once, as `replan bench` does outside its timing: the race times planning alone.
  auto known = make_collision_checker(race.map, geometry::HiddenObstacles::included);
  for (auto _ : state) {
    known.reset_collision_checks();
    geometry::LookupCounter lookups;
    planners::ParameterValues overrides;
    if (planners::find_parameter(planner, "motion_validation")) overrides["motion_validation"] = validation;
    const auto planning =
        planners::make_planner(planner, Random::stream({0xbe7c4, seed++ % 50}), lookups, overrides, kind);
    const planners::PlanningContext context{race.start, race.goal, known, none, 0};
    for (int attempt = 0; attempt < 100 && planning->path().size() < 2; ++attempt) {
      planning->plan(context, planners::Budget::of_work(1e6, known, lookups));
    }
    solved += planning->path().size() >= 2;
    checks += known.collision_checks();
    lookups_total += lookups.lookups;
  }
  state.counters["C.C."] = benchmark::Counter(static_cast<double>(checks), benchmark::Counter::kAvgIterations);
  state.counters["N.N."] = benchmark::Counter(static_cast<double>(lookups_total), benchmark::Counter::kAvgIterations);
  state.counters["solved"] = benchmark::Counter(static_cast<double>(solved), benchmark::Counter::kAvgIterations);
}

}  // namespace

BENCHMARK_CAPTURE(Race, office_ours, "office", "rrt-connect", 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, office_ours_bucket_grid, "office", "rrt-connect", 0,
                  geometry::NearestNeighborsKind::bucket_grid)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, office_ompl_certified, "office", "ompl:RRTConnect", 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, office_ompl_default, "office", "ompl:RRTConnect", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, map2_ours, "800", "rrt-connect", 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, map2_ours_bucket_grid, "800", "rrt-connect", 0, geometry::NearestNeighborsKind::bucket_grid)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, map2_ompl_certified, "800", "ompl:RRTConnect", 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, map2_ompl_default, "800", "ompl:RRTConnect", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, random64_ours, "random64", "rrt-connect", 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, random64_ours_bucket_grid, "random64", "rrt-connect", 0,
                  geometry::NearestNeighborsKind::bucket_grid)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, random64_ompl_certified, "random64", "ompl:RRTConnect", 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Race, random64_ompl_default, "random64", "ompl:RRTConnect", 1)->Unit(benchmark::kMillisecond);
