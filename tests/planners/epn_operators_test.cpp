#include "planners/epn/epn_operators.h"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "geometry/collision/map_collision_checker.h"
#include "support/exact_oracle.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;
using replan::testing::ExactWorld;

namespace {

// 200 x 200, a robot of half-size 2, one block in the middle: its configuration-space
// box is [78, 122]^2.
Map room_with_block() {
  Map map;
  map.bounds = Box{{0, 0}, {200, 200}};
  map.robot_half_size = 2;
  map.obstacles.push_back(Obstacle{0, Box{{80, 80}, {120, 120}}});
  return map;
}

EpnWeights length_only() {
  EpnWeights weights;
  weights.distance = 1;
  return weights;
}

// Around the block over its top.
const std::vector<Point> around_top{{20, 100}, {70, 60}, {130, 60}, {180, 100}};
// Straight through the block.
const std::vector<Point> through{{20, 100}, {180, 100}};

EpnPath evaluated(const std::vector<Point>& points, const CollisionChecker& known) {
  EpnPath path(points);
  path.evaluate(EpnEvaluator(known, length_only()));
  return path;
}

bool certified(const EpnPath& path, const ExactWorld& oracle) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!oracle.is_free(path.segment(i))) return false;
  }
  return true;
}

// The test's operator environment: a world, its evaluator and a stream.
struct Bench {
  explicit Bench(const Map& world, std::uint64_t seed = 1)
      : map(world),
        known(make_collision_checker(map, replan::geometry::HiddenObstacles::included)),
        evaluator(known, length_only()),
        random(seed) {}
  EpnOperatorTools tools() { return {evaluator, random, settings}; }

  Map map;
  CollisionChecker known;
  EpnEvaluator evaluator;
  Random random;
  EpnOperatorSettings settings;
};

}  // namespace

TEST_CASE("each operator works on the paths Xiao et al. give it", "[epn]") {
  const Bench bench(room_with_block());
  const EpnPath feasible = evaluated(around_top, bench.known);
  const EpnPath unfeasible = evaluated(through, bench.known);
  const EpnPath one_node = evaluated({{20, 100}, {100, 30}, {180, 100}}, bench.known);
  REQUIRE(feasible.feasible());
  REQUIRE_FALSE(unfeasible.feasible());
  for (const EpnOperator op : {EpnOperator::mutate_1, EpnOperator::smooth}) {
    CHECK(can_apply(op, feasible));
    CHECK_FALSE(can_apply(op, unfeasible));
  }
  for (const EpnOperator op : {EpnOperator::insert_delete, EpnOperator::repair}) {
    CHECK_FALSE(can_apply(op, feasible));
    CHECK(can_apply(op, unfeasible));
  }
  CHECK(can_apply(EpnOperator::mutate_2, one_node));
  CHECK(can_apply(EpnOperator::delete_node, one_node));
  CHECK_FALSE(can_apply(EpnOperator::delete_node, unfeasible));
  CHECK_FALSE(can_apply(EpnOperator::swap, one_node));
  CHECK(can_apply(EpnOperator::swap, feasible));
  CHECK(can_apply(EpnOperator::crossover, unfeasible));
}

TEST_CASE("crossover joins the first part of each parent to the second part of the other", "[epn]") {
  Bench bench(room_with_block());
  const EpnPath first = evaluated(around_top, bench.known);
  const EpnPath second = evaluated({{20, 100}, {100, 150}, {180, 100}}, bench.known);
  bool recombined = false;
  for (int draw = 0; draw < 50; ++draw) {
    const auto children = replan::planners::crossover(first, second, bench.random);
    const std::vector<Point> a = first.points(), b = second.points();
    bool matched = false;
    for (std::size_t i = 0; i + 1 < a.size(); ++i) {
      for (std::size_t j = 1; j < b.size(); ++j) {
        std::vector<Point> head_of_first(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(i + 1));
        head_of_first.insert(head_of_first.end(), b.begin() + static_cast<std::ptrdiff_t>(j), b.end());
        std::vector<Point> head_of_second(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(j));
        head_of_second.insert(head_of_second.end(), a.begin() + static_cast<std::ptrdiff_t>(i + 1), a.end());
        matched = matched || (children[0].points() == head_of_first && children[1].points() == head_of_second);
      }
    }
    CHECK(matched);
    recombined = recombined || children[0].points() != a;
  }
  CHECK(recombined);
}

TEST_CASE("mutate_1 fine-tunes one node and never returns a path the exact oracle rejects", "[epn]") {
  // Blocks hugging the path, so that many small moves would collide.
  Map map = room_with_block();
  map.obstacles.push_back(Obstacle{1, Box{{60, 40}, {80, 52}}});   // 6 units above the node (70, 60)
  map.obstacles.push_back(Obstacle{2, Box{{95, 64}, {105, 70}}});  // 2 units below the segment at y = 60
  const ExactWorld oracle(map, true);
  Bench bench(map);
  const EpnPath parent = evaluated(around_top, bench.known);
  REQUIRE(parent.feasible());
  int children = 0;
  for (int draw = 0; draw < 500; ++draw) {
    const auto child = replan::planners::mutate_1(parent, bench.tools());
    if (!child) continue;
    ++children;
    REQUIRE(certified(*child, oracle));
    REQUIRE(child->size() == parent.size());
    int moved = 0;
    for (std::size_t i = 0; i < parent.size(); ++i) {
      if (child->point(i) == parent.point(i)) continue;
      ++moved;
      CHECK(i != 0);
      CHECK(i + 1 != parent.size());
      CHECK(std::abs(child->point(i).x - parent.point(i).x) <= bench.settings.fine_tune_radius);
      CHECK(std::abs(child->point(i).y - parent.point(i).y) <= bench.settings.fine_tune_radius);
    }
    CHECK(moved == 1);
  }
  CHECK(children > 50);
}

TEST_CASE("mutate_2 moves one node far, inside the map", "[epn]") {
  Bench bench(room_with_block());
  const EpnPath parent = evaluated(around_top, bench.known);
  double farthest = 0;
  for (int draw = 0; draw < 100; ++draw) {
    const auto child = replan::planners::mutate_2(parent, bench.tools());
    REQUIRE(child);
    int moved = 0;
    for (std::size_t i = 0; i < parent.size(); ++i) {
      if (child->point(i) == parent.point(i)) continue;
      ++moved;
      const Point p = child->point(i);
      CHECK((p.x > 2 && p.x < 198 && p.y > 2 && p.y < 198));
      farthest = std::max(farthest, std::hypot(p.x - parent.point(i).x, p.y - parent.point(i).y));
    }
    CHECK(moved == 1);
  }
  CHECK(farthest > 3 * bench.settings.fine_tune_radius);
}

TEST_CASE("insert-delete puts a node into an unfeasible segment and deletes the node inside the block", "[epn]") {
  Bench bench(room_with_block());
  const EpnPath parent = evaluated({{20, 100}, {100, 100}, {180, 100}}, bench.known);
  REQUIRE_FALSE(parent.node(1).point_free);
  for (int draw = 0; draw < 50; ++draw) {
    const auto child = replan::planners::insert_delete(parent, bench.tools());
    REQUIRE(child);
    REQUIRE(child->size() == 3);
    CHECK(child->point(0) == Point{20, 100});
    CHECK(child->point(2) == Point{180, 100});
    // The new node lies within half the segment's length (40) of a point of its segment.
    const Point inserted = child->point(1);
    CHECK(inserted != Point{100, 100});
    CHECK((inserted.x >= 20 - 40 && inserted.x <= 180 + 40 && std::abs(inserted.y - 100) <= 40));
  }
}

TEST_CASE("delete removes a node its neighbours see past for certain, a needed one at random", "[epn]") {
  Bench bench(room_with_block());
  const EpnPath redundant = evaluated({{20, 20}, {50, 20}, {180, 20}}, bench.known);
  for (int draw = 0; draw < 20; ++draw) {
    const auto child = replan::planners::delete_node(redundant, bench.tools());
    REQUIRE(child);
    CHECK(child->points() == std::vector<Point>{{20, 20}, {180, 20}});
  }
  const EpnPath needed = evaluated(around_top, bench.known);
  int deleted = 0;
  for (int draw = 0; draw < 400; ++draw) {
    const auto child = replan::planners::delete_node(needed, bench.tools());
    if (!child) continue;
    ++deleted;
    CHECK(child->size() == needed.size() - 1);
  }
  CHECK(deleted > 150);
  CHECK(deleted < 250);
  const EpnPath unfeasible = evaluated({{20, 100}, {100, 100}, {180, 100}}, bench.known);
  CHECK(replan::planners::delete_node(unfeasible, bench.tools())->points() ==
        std::vector<Point>{{20, 100}, {180, 100}});
}

TEST_CASE("swap exchanges two adjacent intermediate nodes", "[epn]") {
  Bench bench(room_with_block());
  const EpnPath parent = evaluated(around_top, bench.known);
  const auto child = replan::planners::swap_nodes(parent, bench.tools());
  REQUIRE(child);
  CHECK(child->points() == std::vector<Point>{{20, 100}, {130, 60}, {70, 60}, {180, 100}});
}

TEST_CASE("smooth cuts a corner, the sharper turns more often", "[epn]") {
  Map open_room = room_with_block();
  open_room.obstacles.clear();
  Bench bench(open_room);
  // A right angle at (100, 10), then a turn of about 6 degrees at (100, 100).
  const std::vector<Point> points{{10, 10}, {100, 10}, {100, 100}, {110, 190}};
  EpnPath parent(points);
  parent.evaluate(bench.evaluator);
  int sharp = 0;
  const int draws = 1000;
  for (int draw = 0; draw < draws; ++draw) {
    const auto child = replan::planners::smooth(parent, bench.tools());
    REQUIRE(child);
    REQUIRE(child->size() == 5);
    if (child->point(3) == Point{100, 100}) {
      // The right angle went: a node on each of its segments, in the half next to it.
      ++sharp;
      CHECK(child->point(1).y == 10);
      CHECK((child->point(1).x >= 55 && child->point(1).x < 100));
      CHECK(child->point(2).x == 100);
      CHECK((child->point(2).y > 10 && child->point(2).y <= 55));
    } else {
      CHECK(child->point(1) == Point{100, 10});
    }
  }
  const double right_angle = std::atan2(1.0, 0.0);
  const double slight = std::atan2(900.0, 8100.0);
  CHECK(static_cast<double>(sharp) / draws == Approx(right_angle / (right_angle + slight)).margin(0.03));
}

TEST_CASE("repair pulls the segment around the block's corners, on either side", "[epn]") {
  const Map map = room_with_block();
  const ExactWorld oracle(map, true);
  Bench bench(map);
  const EpnPath parent = evaluated(through, bench.known);
  const double m = bench.settings.repair_margin;
  const std::vector<Point> over{{20, 100}, {78 - m, 78 - m}, {122 + m, 78 - m}, {180, 100}};
  const std::vector<Point> under{{20, 100}, {78 - m, 122 + m}, {122 + m, 122 + m}, {180, 100}};
  int over_count = 0, under_count = 0;
  for (int draw = 0; draw < 100; ++draw) {
    const auto child = replan::planners::repair(parent, bench.tools());
    REQUIRE(child);
    const std::vector<Point> points = child->points();
    over_count += points == over ? 1 : 0;
    under_count += points == under ? 1 : 0;
    CHECK(certified(*child, oracle));
  }
  CHECK(over_count + under_count == 100);
  CHECK(over_count > 25);
  CHECK(under_count > 25);
}

// Two of five segments through the block, every node free, so that nothing is deleted: the
// node goes into either unfeasible segment, as often into one as into the other.
TEST_CASE("insert-delete picks its unfeasible segment uniformly among the unfeasible ones", "[epn]") {
  Bench bench(room_with_block());
  const std::vector<Point> points{{20, 100}, {60, 100}, {140, 100}, {140, 160}, {60, 40}, {20, 40}};
  const EpnPath parent = evaluated(points, bench.known);
  for (std::size_t i = 0; i + 1 < parent.size(); ++i) REQUIRE((parent.node(i).crossings > 0) == (i == 1 || i == 3));
  std::array<int, 7> inserted_at{};
  const int draws = 400;
  for (int draw = 0; draw < draws; ++draw) {
    const auto child = replan::planners::insert_delete(parent, bench.tools());
    REQUIRE(child);
    REQUIRE(child->size() == points.size() + 1);
    for (std::size_t k = 1; k + 1 < child->size(); ++k) {
      std::vector<Point> without = child->points();
      without.erase(without.begin() + static_cast<std::ptrdiff_t>(k));
      if (without == points) ++inserted_at[k];
    }
  }
  // Node 2 starts the new half of segment 1, node 4 that of segment 3.
  CHECK(inserted_at[2] + inserted_at[4] == draws);
  CHECK(inserted_at[2] > draws / 2 - 50);
  CHECK(inserted_at[4] > draws / 2 - 50);
}
