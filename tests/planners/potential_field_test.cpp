#include "planners/lattice/potential_field.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "experiments/scenario/free_space_connectivity.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "planners/catalogue/planner_catalogue.h"
#include "support/exact_oracle.h"
#include "support/fixed_problem.h"
#include "support/test_files.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;
using replan::test_support::source;

namespace {

struct Descent {
  bool reached = false;
  bool drove_free = true;  // every piece driven is free for the exact oracle
};

// The navigator drives from `start` at the thesis's 7.5 units a tick until it reaches the
// goal or gives up (stands still for 100 ticks).
Descent drive(const Map& map, Point start, const CollisionChecker& known, const replan::testing::ExactWorld& exact,
              std::uint64_t seed) {
  LookupCounter lookups;
  auto planner = replan::testing::make_planner(*find_planner("potential-field"), lookups, seed);
  const WorldChanges none;
  Point robot = start;
  Descent descent;
  for (int tick = 0, still = 0; still < 100 && tick < 5000; ++tick) {
    planner->plan({robot, *map.goal, known, none, tick * 0.05}, Budget::of_work(2000, known, lookups));
    if (!planner->may_advance()) {
      ++still;
      continue;
    }
    const std::vector<Point> driven = planner->advance_robot(7.5);
    for (std::size_t i = 1; i < driven.size(); ++i) {
      if (!exact.is_free({driven[i - 1], driven[i]})) descent.drove_free = false;
    }
    robot = planner->path().front();
    still = 0;
    if (robot == *map.goal) {
      descent.reached = true;
      break;
    }
  }
  return descent;
}

}  // namespace

TEST_CASE("potential-field reaches the goal from 100 random free starts on both static thesis maps",
          "[potential-field]") {
  const std::string map_file = GENERATE(std::string("data/maps/office.rmap"), std::string("data/maps/800.rmap"));
  const Map map = read_map(source(map_file));
  const CollisionChecker known = make_collision_checker(map, HiddenObstacles::included);
  const replan::testing::ExactWorld exact(map, true);
  Random random(0x9f1e1d);
  int starts = 0;
  int reached = 0;
  int drove_free = 0;
  while (starts < 100) {
    const Point start{random.uniform(known.map_bounds().min.x, known.map_bounds().max.x),
                      random.uniform(known.map_bounds().min.y, known.map_bounds().max.y)};
    // Free starts from which the goal can be reached at all, decided exactly.
    if (!replan::experiments::free_space_connects(map, start, *map.goal)) continue;
    ++starts;
    const Descent descent = drive(map, start, known, exact, static_cast<std::uint64_t>(starts));
    if (descent.reached) {
      ++reached;
    } else {
      UNSCOPED_INFO(map_file << ": stuck from (" << start.x << ", " << start.y << ")");
    }
    if (descent.drove_free) ++drove_free;
  }
  CHECK(reached == 100);
  CHECK(drove_free == 100);
}

TEST_CASE("potential-field's repulsion keeps the robot further from a moving obstacle beside its way",
          "[potential-field]") {
  // An open room, and a moving square whose inflated box [190, 210] x [102, 122] leaves the
  // straight way from start to goal (y = 100) free by 2 units.
  Map map;
  map.bounds = {{0, 0}, {400, 200}};
  map.robot_half_size = 5;
  map.start = Point{50, 100};
  map.goal = Point{350, 100};
  CollisionChecker known = make_collision_checker(map, HiddenObstacles::included);
  const Box inflated{{190, 102}, {210, 122}};
  known.set_moving(0, {{195, 107}, {205, 117}});
  LookupCounter lookups;
  const WorldChanges none;
  const PlanningContext context{*map.start, *map.goal, known, none, 0};
  // The least distance to the inflated box of points every 0.1 units along the path.
  const auto clearance = [&](const Path& path) {
    double least = 1e9;
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Point a = path.waypoints()[i - 1];
      const Point b = path.waypoints()[i];
      const int steps = static_cast<int>(distance(a, b) * 10) + 1;
      for (int k = 0; k <= steps; ++k) {
        const double t = static_cast<double>(k) / steps;
        const Point p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        const double dx = std::max({inflated.min.x - p.x, 0.0, p.x - inflated.max.x});
        const double dy = std::max({inflated.min.y - p.y, 0.0, p.y - inflated.max.y});
        least = std::min(least, std::hypot(dx, dy));
      }
    }
    return least;
  };
  auto blind = replan::testing::make_planner(*find_planner("potential-field"), lookups, 1, {{"influence_distance", 0}});
  blind->plan(context, Budget::of_work(1e9, known, lookups));
  auto wary = replan::testing::make_planner(*find_planner("potential-field"), lookups, 1);
  wary->plan(context, Budget::of_work(1e9, known, lookups));
  REQUIRE(blind->path().back() == *map.goal);
  REQUIRE(wary->path().back() == *map.goal);
  CHECK(clearance(blind->path()) <= 2);
  CHECK(clearance(wary->path()) >= 5);
}
