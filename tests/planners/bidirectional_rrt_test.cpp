#include "planners/core/bidirectional_rrt.h"

#include <catch2/catch.hpp>

#include "planners/core/extend.h"
#include "planners/core/path.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;

namespace {

// A 100 x 100 room split by a wall with a gap at the bottom: x in [45, 55], y in [0, 80].
CollisionChecker wall_with_gap() {
  CollisionChecker checker(Box{{0, 0}, {100, 100}}, 1);
  checker.add_static(Obstacle{0, Box{{45, 0}, {55, 80}}});
  return checker;
}

}  // namespace

TEST_CASE("extend adds the target when the motion is free", "[rrt]") {
  const CollisionChecker checker = wall_with_gap();
  LookupCounter lookups;
  RrtTree tree({10, 10}, NearestNeighborsKind::brute_force, lookups);
  const auto extension = extend(tree, {20, 30}, checker);
  CHECK(extension.result == ExtendResult::reached);
  CHECK(tree.point(extension.node) == Point{20, 30});
  CHECK(tree.parent(extension.node) == 0);
  CHECK(lookups.lookups == 1);
  CHECK(checker.collision_checks() == 1);
}

TEST_CASE("extend adds the midpoint to the first contact when blocked", "[rrt]") {
  const CollisionChecker checker = wall_with_gap();
  LookupCounter lookups;
  RrtTree tree({10, 40}, NearestNeighborsKind::brute_force, lookups);
  // The robot (half-size 1) meets the wall inflated to x = 44 at (44, 40): the midpoint
  // between the node and that contact is (27, 40).
  const auto extension = extend(tree, {90, 40}, checker);
  CHECK(extension.result == ExtendResult::advanced);
  CHECK(tree.point(extension.node) == Point{27, 40});
  CHECK(checker.collision_checks() == 2);  // the contact, then the certified midpoint motion
}

TEST_CASE("the bidirectional RRT joins through the gap, on a free path", "[rrt]") {
  const CollisionChecker checker = wall_with_gap();
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    LookupCounter lookups;
    Random random(seed);
    BidirectionalRrt search({10, 10}, {90, 10}, NearestNeighborsKind::logarithmic, lookups);
    int iterations = 0;
    while (!search.iterate(random, checker) && iterations < 100'000) ++iterations;
    REQUIRE(search.connected());
    const Path path(search.path());
    CHECK(path.front() == Point{10, 10});
    CHECK(path.back() == Point{90, 10});
    CHECK(path.is_free(checker));
    // Through the gap below the wall, so at least around the wall's end at y = 80.
    CHECK(path.length() > 2 * std::hypot(35, 70));
  }
}

TEST_CASE("a straight free path is found at the first iteration", "[rrt]") {
  const CollisionChecker checker = wall_with_gap();
  LookupCounter lookups;
  Random random(1);
  BidirectionalRrt search({10, 90}, {90, 90}, NearestNeighborsKind::kd_tree, lookups);
  CHECK(search.iterate(random, checker));
  CHECK(search.path() == std::vector<Point>{{10, 90}, {90, 90}});
}
