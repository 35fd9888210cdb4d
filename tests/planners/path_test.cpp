#include "planners/core/path.h"

#include <catch2/catch.hpp>

using namespace replan::geometry;
using replan::planners::Path;

TEST_CASE("a path advances by distance, landing exactly on waypoints", "[path]") {
  Path path({{0, 0}, {3, 4}, {3, 10}});
  CHECK(path.length() == 11);
  CHECK(path.advance(2.5) == std::vector<Point>{{0, 0}, {1.5, 2}});
  CHECK(path.size() == 3);
  // 2.5 units are left to (3, 4), then 1 more along the second leg.
  CHECK(path.advance(3.5) == std::vector<Point>{{1.5, 2}, {3, 4}, {3, 5}});
  CHECK(path.size() == 2);
  CHECK(path.advance(100) == std::vector<Point>{{3, 5}, {3, 10}});
  CHECK(path.size() == 1);
  CHECK(path.advance(1) == std::vector<Point>{{3, 10}});
  CHECK(Path().advance(1).empty());
}

TEST_CASE("a path is free when every leg is, and its check is counted", "[path]") {
  CollisionChecker checker(Box{{0, 0}, {10, 10}}, 0);
  checker.add_static(Obstacle{0, Box{{4, 4}, {6, 6}}});
  Path around({{1, 1}, {1, 9}, {9, 9}});
  CHECK(around.is_free(checker));
  CHECK(checker.collision_checks() == 2);
  // Touching the obstacle's corner is a collision (closed sets); the check stops there.
  Path through({{1, 1}, {4, 4}, {9, 9}});
  CHECK_FALSE(through.is_free(checker));
  CHECK(checker.collision_checks() == 3);
}
