#include "planners/lattice/dstar_lite.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "planners/catalogue/planner_catalogue.h"
#include "support/fixed_problem.h"
#include "support/lattice_astar.h"
#include "support/test_files.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;
using replan::test_support::source;

namespace {

constexpr double cell_size = 10;

bool same_cost(double repaired, double from_scratch) {
  if (std::isinf(repaired) || std::isinf(from_scratch)) return repaired == from_scratch;
  // The two sum the same edge lengths in different orders.
  return std::abs(repaired - from_scratch) <= 1e-9 * from_scratch;
}

Box square(Point centre, double half) {
  return {{centre.x - half, centre.y - half}, {centre.x + half, centre.y + half}};
}

struct Comparison {
  int ticks = 0;
  int agreed = 0;
  int unreachable = 0;   // ticks where both found no path
  int spread = 0;        // ticks whose repair needed more than one call
  int path_as_long = 0;  // ticks with a path whose free edges sum to the repaired cost
};

// Map 1 with its six hidden obstacles revealed one by one, eight moving squares on a random
// walk, one of which parks on the goal for a while, and the robot driving D* Lite's lattice
// path: after every change, D* Lite's repaired cost against A* from scratch. The repair gets
// `work_per_call` a call, called again until it is done.
Comparison compare_with_astar(double work_per_call) {
  const Map map = read_map(source("data/maps/office-partial.rmap"));
  CollisionChecker known = make_collision_checker(map, HiddenObstacles::excluded);
  LookupCounter lookups;
  std::vector<Obstacle> hidden;
  for (const Obstacle& obstacle : map.obstacles) {
    if (obstacle.kind == ObstacleKind::hidden) hidden.push_back(obstacle);
  }
  REQUIRE(hidden.size() == 6);
  Random random(0xd57a);
  const ObstacleId first_moving = static_cast<ObstacleId>(map.obstacles.size());
  std::vector<Box> moving;
  while (moving.size() < 8) {
    const Point at{random.uniform(20, 780), random.uniform(20, 580)};
    if (known.is_free(at)) moving.push_back(square(at, 5));
  }
  for (std::size_t i = 0; i < moving.size(); ++i)
    known.set_moving(first_moving + static_cast<ObstacleId>(i), moving[i]);

  Point robot = *map.start;
  const Point goal = *map.goal;
  Lattice lattice(known.map_bounds(), cell_size, ObstacleScope::static_and_moving, robot, goal);
  DStarLiteSearch search(lattice);
  Comparison result;
  for (int tick = 0; tick < 160; ++tick) {
    WorldChanges changes;
    if (tick % 20 == 10 && !hidden.empty()) {
      known.add_static(hidden.back());
      changes.appeared.push_back(hidden.back());
      hidden.pop_back();
    }
    for (std::size_t i = 0; i < moving.size(); ++i) {
      const Box before = moving[i];
      Point centre{(before.min.x + before.max.x) / 2 + random.uniform(-8, 8),
                   (before.min.y + before.max.y) / 2 + random.uniform(-8, 8)};
      if (i == 0 && tick >= 60 && tick < 80) centre = goal;  // the goal is walled off
      moving[i] = square(centre, 5);
      known.set_moving(first_moving + static_cast<ObstacleId>(i), moving[i]);
      changes.moved.push_back({first_moving + static_cast<ObstacleId>(i), before, moving[i]});
    }
    search.apply(changes, known.robot_half_size());
    search.move_robot(robot);
    int calls = 1;
    while (!search.compute(known, Budget::of_work(work_per_call, known, lookups))) ++calls;
    if (calls > 1) ++result.spread;
    const double expected = replan::testing::lattice_astar_cost(known, cell_size, robot, goal);
    ++result.ticks;
    if (same_cost(search.cost_to_goal(), expected)) {
      ++result.agreed;
    } else {
      UNSCOPED_INFO("tick " << tick << ": D* Lite " << search.cost_to_goal() << ", A* " << expected);
    }
    if (std::isinf(expected)) ++result.unreachable;
    if (std::isinf(search.cost_to_goal())) continue;
    std::vector<Point> points;
    for (const Lattice::Vertex v : search.path(known)) points.push_back(lattice.point(v));
    if (points.empty()) continue;
    Path ahead(points);
    if (ahead.is_free(known) && same_cost(ahead.length(), search.cost_to_goal())) {
      ++result.path_as_long;
    }
    ahead.advance(7.5);
    robot = ahead.front();
  }
  return result;
}

}  // namespace

TEST_CASE("D* Lite's repaired cost equals A* from scratch after every change of the known world", "[dstar-lite]") {
  const double work_per_call = GENERATE(1e12, 300.0);
  const Comparison result = compare_with_astar(work_per_call);
  CHECK(result.agreed == result.ticks);
  CHECK(result.path_as_long == result.ticks - result.unreachable);
  // The walk did what it is for: the goal was cut off for a while, and the small budget
  // made repairs span several calls.
  CHECK(result.unreachable > 0);
  if (work_per_call < 1000) CHECK(result.spread > 0);
}

TEST_CASE("dstar-lite offers a lattice path to the goal on map 1 and drives it", "[dstar-lite]") {
  const Map map = read_map(source("data/maps/office.rmap"));
  const CollisionChecker known = make_collision_checker(map, HiddenObstacles::included);
  LookupCounter lookups;
  auto planner = replan::testing::make_planner(*find_planner("dstar-lite"), lookups, 1);
  const WorldChanges none;
  const PlanningContext context{*map.start, *map.goal, known, none, 0};
  REQUIRE(replan::testing::plan_until_path(*planner, context, lookups, 50));
  // Shortened, the path has far fewer waypoints than the lattice path it came from.
  std::vector<Segment> lattice_path;
  planner->append_tree_edges(lattice_path);
  CHECK(planner->path().size() < lattice_path.size() / 4);
  CHECK(planner->path().length() >= distance(*map.start, *map.goal));
}
