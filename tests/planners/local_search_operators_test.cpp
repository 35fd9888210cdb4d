#include "planners/multistage/local_search_operators.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "support/exact_oracle.h"
#include "support/segment_cases.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;
using replan::testing::ExactWorld;

namespace {

// A 100 x 100 room with one block and a robot of half-size 1.
Map room_with_block(Box block) {
  Map map;
  map.bounds = Box{{0, 0}, {100, 100}};
  map.obstacles.push_back(Obstacle{0, block});
  map.robot_half_size = 1;
  return map;
}

bool oracle_finds_free(const ExactWorld& oracle, const std::vector<Point>& path) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!oracle.is_free({path[i - 1], path[i]})) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("arc inserts a square arc beside a blocked segment only when it is free", "[multistage][operators]") {
  // The block, inflated to [44, 56] x [39, 61], cuts the horizontal segment at y = 50. An
  // arc along x keeps a middle segment at y = 50, always blocked; one along y clears the
  // block when the offset exceeds 11.
  const Map map = room_with_block(Box{{45, 40}, {55, 60}});
  const CollisionChecker known = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  const ExactWorld oracle(map, true);
  const std::vector<Point> blocked{{10, 50}, {90, 50}};
  int accepted = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Random random(seed);
    std::vector<Point> path = blocked;
    const std::uint64_t checks_before = known.collision_checks();
    if (!try_arc(path, 0, 40, known, random)) {
      CHECK(path == blocked);
      continue;
    }
    ++accepted;
    REQUIRE(path.size() == 4);
    CHECK(path.front() == blocked.front());
    CHECK(path.back() == blocked.back());
    CHECK(path[1].x == 10);
    CHECK(path[2].x == 90);
    CHECK(path[1].y == path[2].y);
    const double offset = std::abs(path[1].y - 50);
    CHECK(offset > 11);
    CHECK(offset < 40);
    CHECK(known.collision_checks() - checks_before == 3);
    CHECK(oracle_finds_free(oracle, path));
  }
  // About half the draws go along y, and 29 of their 40 units of offset clear the block.
  CHECK(accepted > 40);
  CHECK(accepted < 110);
}

TEST_CASE("mut moves the point before a blocked segment only where both its segments are free",
          "[multistage][operators]") {
  // b = (30, 30) to c = (90, 30) crosses the block, inflated to [49, 61] x [19, 41].
  const Map map = room_with_block(Box{{50, 20}, {60, 40}});
  const CollisionChecker known = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  const ExactWorld oracle(map, true);
  const std::vector<Point> blocked{{10, 80}, {30, 30}, {90, 30}};
  int accepted = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Random random(seed);
    std::vector<Point> path = blocked;
    if (!try_mutation(path, 1, 40, known, random)) {
      CHECK(path == blocked);
      continue;
    }
    ++accepted;
    REQUIRE(path.size() == 3);
    CHECK(path[0] == blocked[0]);
    CHECK(path[2] == blocked[2]);
    CHECK(std::abs(path[1].x - 30) < 40);
    CHECK(std::abs(path[1].y - 30) < 40);
    CHECK(oracle_finds_free(oracle, path));
  }
  CHECK(accepted > 20);
  CHECK(accepted < 180);
}

TEST_CASE("the operators refuse to touch what is not there or must not move", "[multistage][operators]") {
  const CollisionChecker known(Box{{0, 0}, {100, 100}}, 1);
  Random random(1);
  std::vector<Point> path{{10, 10}, {50, 50}, {90, 10}};
  CHECK_THROWS_AS(try_arc(path, 2, 10, known, random), std::invalid_argument);
  CHECK_THROWS_AS(try_mutation(path, 0, 10, known, random), std::invalid_argument);
  CHECK_THROWS_AS(try_mutation(path, 2, 10, known, random), std::invalid_argument);
  CHECK(known.collision_checks() == 0);
}

TEST_CASE("arc and mut as accepted are free for the exact oracle, near corners and edges too",
          "[multistage][operators]") {
  const Map map = replan::geometry::read_map(std::filesystem::path(REPLAN_SOURCE_DIR) / "data/maps/office.rmap");
  const CollisionChecker known = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  const ExactWorld oracle(map, true);
  std::vector<Box> inflated;
  for (const auto& indexed : known.static_obstacles().boxes()) inflated.push_back(indexed.box);
  replan::testing::SegmentCases cases(map.bounds, inflated, 11);
  Random random(5);
  int accepted = 0;
  // Small offsets slide points along the edges the cases start on; large ones cross walls.
  for (const double vicinity : {0.5, 5.0, 40.0}) {
    for (int i = 0; i < 3000; ++i) {
      const auto first = cases.next();
      const auto second = cases.next();
      std::vector<Point> path{first.source, first.target, second.target};
      const std::size_t segment = random.below(2);
      std::vector<Point> arced = path;
      if (try_arc(arced, segment, vicinity, known, random)) {
        ++accepted;
        INFO("arc on " << segment << " with vicinity " << vicinity);
        CHECK(oracle.is_free({arced[segment], arced[segment + 1]}));
        CHECK(oracle.is_free({arced[segment + 1], arced[segment + 2]}));
        CHECK(oracle.is_free({arced[segment + 2], arced[segment + 3]}));
      }
      if (try_mutation(path, 1, vicinity, known, random)) {
        ++accepted;
        INFO("mut with vicinity " << vicinity);
        CHECK(oracle_finds_free(oracle, path));
      }
    }
  }
  CHECK(accepted > 100);
}
