#include "planners/core/post_process.h"

#include <catch2/catch.hpp>

using namespace replan::geometry;
using namespace replan::planners;

TEST_CASE("postProcess straightens a zig-zag in free space", "[post-process]") {
  const CollisionChecker empty(Box{{0, 0}, {100, 100}}, 1);
  const Path zigzag({{10, 10}, {20, 30}, {30, 10}, {40, 30}, {50, 10}});
  CHECK(post_process(zigzag, empty).waypoints() == std::vector<Point>{{10, 10}, {50, 10}});
}

TEST_CASE("postProcess keeps the corners an obstacle needs", "[post-process]") {
  CollisionChecker checker(Box{{0, 0}, {100, 100}}, 1);
  checker.add_static(Obstacle{0, Box{{40, 0}, {60, 50}}});
  // Around the block's lower corners (y down): both corners are needed, the rest is not.
  const Path around({{10, 10}, {20, 40}, {35, 60}, {50, 62}, {65, 60}, {90, 10}});
  const Path shortened = post_process(around, checker);
  CHECK(shortened.waypoints() == std::vector<Point>{{10, 10}, {35, 60}, {65, 60}, {90, 10}});
  CHECK(shortened.is_free(checker));
}
