// The collision checker against hand-worked cases and against the exact rational oracle.
#include <catch2/catch.hpp>
#include <optional>
#include <random>

#include "geometry/collision/collision_checker.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/exact/segment_box.h"
#include "geometry/maps/map_reader.h"
#include "support/exact_oracle.h"
#include "support/floating_slab_test.h"
#include "support/segment_cases.h"
#include "support/test_scale.h"

using namespace replan::geometry;

namespace {

// The square [10, 20]^2 in a 100 x 100 map, point robot.
CollisionChecker unit_world() {
  CollisionChecker checker({{0, 0}, {100, 100}}, 0);
  checker.add_static({7, {{10, 10}, {20, 20}}, ObstacleKind::static_obstacle});
  return checker;
}

// Coordinates are multiples of `quantum`, or arbitrary doubles when it is 0.
Map random_map(std::uint64_t seed, std::size_t count, double half_size, double quantum) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> x(0, 800), y(0, 600), size(0.5, 40);
  Map map;
  map.bounds = {{0, 0}, {800, 600}};
  map.robot_half_size = half_size;
  for (std::size_t i = 0; i < count; ++i) {
    double x0 = x(random), y0 = y(random), w = size(random), h = size(random) / 4;
    if (i % 2) std::swap(w, h);  // thin walls both ways, as in the thesis's maps
    if (quantum > 0) {
      const auto snap = [quantum](double v) { return std::ceil(v / quantum) * quantum; };
      x0 = snap(x0), y0 = snap(y0), w = snap(w), h = snap(h);
    }
    const auto kind = i % 7 == 0 ? ObstacleKind::hidden : ObstacleKind::static_obstacle;
    map.obstacles.push_back({static_cast<replan::geometry::ObstacleId>(i), {{x0, y0}, {x0 + w, y0 + h}}, kind});
  }
  return map;
}

std::vector<Box> inflated_boxes(const CollisionChecker& checker) {
  std::vector<Box> boxes;
  for (const auto& indexed : checker.static_obstacles().boxes()) boxes.push_back(indexed.box);
  return boxes;
}

// Compares the checker with the oracle on `count` cases; returns the number of disagreements.
std::size_t disagreements_with_oracle(const Map& map, std::size_t count, std::uint64_t seed,
                                      std::optional<double> cell_size = std::nullopt) {
  const CollisionChecker checker =
      make_collision_checker(map, replan::geometry::HiddenObstacles::included,
                             cell_size.value_or(CollisionChecker::default_cell_size(map.bounds)));
  const replan::testing::ExactWorld oracle(map, true);
  replan::testing::SegmentCases cases({{-10, -10}, {810, 610}}, inflated_boxes(checker), seed);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Segment s = cases.next();
    const bool free = checker.is_free(s);
    if (free != oracle.is_free(s)) {
      ++wrong;
      continue;
    }
    // first_contact must name an obstacle the oracle confirms is met, at the least entry.
    const auto contact = checker.first_contact(s);
    const auto exact_first = oracle.first_obstacle(s);
    if (contact.has_value() == free) ++wrong;
    if (exact_first && contact && contact->obstacle != replan::geometry::map_boundary_id) {
      const auto& met = oracle.boxes();
      const auto named = std::find_if(met.begin(), met.end(), [&](const auto& b) { return b.id == contact->obstacle; });
      const auto entry = replan::testing::exact_entry(s, *named);
      if (!entry || abs(*entry - exact_first->parameter) > mpq_class(1, 1000000000)) ++wrong;
    }
    if (exact_first && oracle.is_inside_free_bounds(s.source) && oracle.is_inside_free_bounds(s.target) &&
        (!contact || contact->obstacle == replan::geometry::map_boundary_id)) {
      ++wrong;
    }
  }
  return wrong;
}

}  // namespace

TEST_CASE("hand-worked degenerate cases follow closed-set semantics", "[collision]") {
  const CollisionChecker checker = unit_world();
  // Touching a corner, an edge, running along an edge: all blocked.
  CHECK_FALSE(checker.is_free(Segment{{0, 0}, {10, 10}}));
  CHECK_FALSE(checker.is_free(Segment{{5, 10}, {30, 10}}));   // collinear with the top edge
  CHECK_FALSE(checker.is_free(Segment{{5, 15}, {10, 15}}));   // ends on the left edge
  CHECK_FALSE(checker.is_free(Segment{{15, 25}, {25, 15}}));  // the line x + y = 40 touches only (20, 20)
  CHECK_FALSE(checker.is_free(Point{20, 20}));
  CHECK_FALSE(checker.is_free(Segment{{20, 20}, {20, 20}}));  // zero length on the corner
  // Just off: free.
  CHECK(checker.is_free(Segment{{5, 9.999999999}, {30, 9.999999999}}));
  CHECK(checker.is_free(Segment{{15, 25.000000001}, {25, 15.000000001}}));
  CHECK(checker.is_free(Point{20.000000000000004, 20}));
  CHECK(checker.is_free(Segment{{21, 5}, {21, 50}}));
  // The map's boundary is closed too.
  CHECK_FALSE(checker.is_free(Point{0, 50}));
  CHECK_FALSE(checker.is_free(Segment{{50, 50}, {100, 50}}));
  CHECK(checker.is_free(Segment{{50, 50}, {99.99, 50}}));
}

TEST_CASE("a square robot is exact Minkowski inflation", "[collision]") {
  CollisionChecker checker({{0, 0}, {100, 100}}, 5);
  checker.add_static({0, {{40, 40}, {60, 60}}, ObstacleKind::static_obstacle});
  CHECK_FALSE(checker.is_free(Point{35, 50}));  // the robot's right side touches x = 40
  CHECK(checker.is_free(Point{34.99, 50}));
  CHECK_FALSE(checker.is_free(Point{35, 35}));  // corner to corner
  CHECK(checker.is_free(Segment{{30, 34.9}, {70, 34.9}}));
  CHECK_FALSE(checker.is_free(Point{5, 50}));  // touches the map's left side
  CHECK(checker.is_free(Point{5.01, 50}));
}

TEST_CASE("first contact names the nearest obstacle along the motion", "[collision]") {
  CollisionChecker checker({{0, 0}, {100, 100}}, 0);
  checker.add_static({3, {{60, 40}, {70, 60}}, ObstacleKind::static_obstacle});
  checker.add_static({4, {{30, 40}, {40, 60}}, ObstacleKind::static_obstacle});
  checker.set_moving(9, {{20, 45}, {22, 55}});
  const Segment across{{10, 50}, {90, 50}};
  const auto with_moving = checker.first_contact(across);
  REQUIRE(with_moving);
  CHECK(with_moving->obstacle == 9);
  CHECK(with_moving->point.x == Approx(20));
  const auto static_only = checker.first_contact(across, ObstacleScope::static_only);
  REQUIRE(static_only);
  CHECK(static_only->obstacle == 4);
  CHECK(static_only->parameter == Approx(0.25));
  CHECK(static_only->point == Point{30, 50});
  const auto out = checker.first_contact(Segment{{95, 10}, {105, 10}});
  REQUIRE(out);
  CHECK(out->obstacle == replan::geometry::map_boundary_id);
  CHECK(out->point.x == Approx(100));
  CHECK_FALSE(checker.first_contact(Segment{{10, 10}, {90, 10}}));
}

TEST_CASE("moving obstacles move without touching the static index", "[collision]") {
  CollisionChecker checker({{0, 0}, {100, 100}}, 1);
  checker.set_moving(1, {{50, 50}, {52, 52}});
  CHECK_FALSE(checker.is_free(Point{49, 51}));  // the robot's right side touches x = 50
  CHECK(checker.is_free(Point{48.99, 51}));
  CHECK(checker.is_free(Point{51, 51}, ObstacleScope::static_only));
  checker.set_moving(1, {{10, 10}, {12, 12}});
  CHECK(checker.is_free(Point{51, 51}));
  CHECK_FALSE(checker.is_free(Point{11, 11}));
  checker.remove_moving(1);
  CHECK(checker.is_free(Point{11, 11}));
  CHECK(checker.static_obstacles().size() == 0);
}

TEST_CASE("every question is counted once", "[collision]") {
  const CollisionChecker checker = unit_world();
  checker.is_free(Point{1, 1});
  checker.is_free(Segment{{1, 1}, {2, 2}});
  checker.first_contact(Segment{{1, 1}, {2, 2}});
  CHECK(checker.collision_checks() == 3);
}

TEST_CASE("agrees with the exact oracle on random maps, degenerate cases included", "[collision][oracle]") {
  SECTION("arbitrary double coordinates, point robot") {
    CHECK(disagreements_with_oracle(random_map(11, 1600, 0, 0), replan::testing::scaled_cases(100000), 1) == 0);
  }
  SECTION("integer coordinates, square robot of half-size 5") {
    CHECK(disagreements_with_oracle(random_map(12, 1600, 5, 1), replan::testing::scaled_cases(100000), 2) == 0);
  }
  SECTION("coordinates on a 1/1024 grid, half-size 0.25: inflation still exact") {
    CHECK(disagreements_with_oracle(random_map(13, 400, 0.25, 1.0 / 1024), 30000, 3) == 0);
  }
}

// first_contact stops walking the grid once no unvisited box can enter sooner; with cells
// far smaller and far larger than the boxes the answers must stay the oracle's.
TEST_CASE("first contact agrees with the exact oracle whatever the grid's cell size", "[collision][oracle]") {
  for (const double cell_size : {2.0, 7.5, 60.0, 400.0}) {
    INFO("cell size " << cell_size);
    CHECK(disagreements_with_oracle(random_map(14, 800, 2, 1), replan::testing::scaled_cases(20000), 8, cell_size) ==
          0);
  }
}

TEST_CASE("agrees with the exact oracle on the bundled thesis maps", "[collision][oracle]") {
  for (const char* name : {"office-partial.rmap", "800-partial.rmap"}) {
    INFO(name);
    const Map map = replan::geometry::read_map(std::string(REPLAN_SOURCE_DIR "/data/maps/") + name);
    CHECK(disagreements_with_oracle(map, replan::testing::scaled_cases(100000), 6) == 0);
  }
}

TEST_CASE("point queries agree with the exact oracle, boundaries included", "[collision][oracle]") {
  const Map map = replan::geometry::read_map(REPLAN_SOURCE_DIR "/data/maps/800-partial.rmap");
  const CollisionChecker checker = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  const replan::testing::ExactWorld oracle(map, true);
  replan::testing::SegmentCases cases({{-10, -10}, {810, 610}}, inflated_boxes(checker), 7);
  std::size_t wrong = 0;
  for (int i = 0; i < replan::testing::scaled_cases(100000); ++i) {
    // Both ends of the case segments: uniform points, corners and points on edges.
    const Segment s = cases.next();
    for (const Point p : {s.source, s.target}) wrong += checker.is_free(p) != oracle.is_free({p, p});
  }
  CHECK(wrong == 0);
}

TEST_CASE("inflation that cannot be exact rounds outward: never free where the oracle is blocked",
          "[collision][oracle]") {
  const Map map = random_map(14, 400, 0.1, 0);  // 0.1 has no exact double
  const CollisionChecker checker = make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  const replan::testing::ExactWorld oracle(map, true);
  replan::testing::SegmentCases cases(map.bounds, inflated_boxes(checker), 4);
  std::size_t free_but_blocked = 0;
  for (int i = 0; i < 30000; ++i) {
    const Segment s = cases.next();
    if (checker.is_free(s) && !oracle.is_free(s)) ++free_but_blocked;
  }
  CHECK(free_but_blocked == 0);
}

TEST_CASE("a floating-point slab test errs on grazing segments where the exact test does not", "[collision][oracle]") {
  // Segments through a corner of the box [0.1, 0.7] x [0.2, 0.9], with ends mirrored and
  // rounded: each either grazes the corner exactly, clips it, or misses it by an ulp.
  const Box box{{0.1, 0.2}, {0.7, 0.9}};
  const replan::testing::ExactBox exact_box = replan::testing::exact_inflate(box, 0);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> offset(-3, 3);
  int slab_wrong = 0, exact_wrong = 0;
  for (int i = 0; i < 20000; ++i) {
    const Point corner = i % 2 ? box.min : box.max;
    const Point p{corner.x + offset(random), corner.y + offset(random)};
    const Segment s{p, {2 * corner.x - p.x, 2 * corner.y - p.y}};
    const bool truth = replan::testing::exact_entry(s, exact_box).has_value();
    slab_wrong += replan::testing::floating_slab_test(s, box) != truth;
    exact_wrong += replan::geometry::do_intersect(s, box) != truth;
  }
  CHECK(exact_wrong == 0);
  CHECK(slab_wrong > 0);
  WARN("floating slab test wrong on " << slab_wrong << " of 20000 grazing segments");
}

namespace {

// What a checker answers and counts over a fixed set of queries, to compare checkers by.
struct Answers {
  std::vector<bool> free;
  std::vector<ObstacleId> first_obstacle;
  std::vector<double> first_parameter;
  std::uint64_t collision_checks = 0;
  CollisionWork work;
  bool operator==(const Answers& other) const {
    return free == other.free && first_obstacle == other.first_obstacle && first_parameter == other.first_parameter &&
           collision_checks == other.collision_checks && work.cells_walked == other.work.cells_walked &&
           work.static_rectangles_tested == other.work.static_rectangles_tested &&
           work.moving_rectangles_tested == other.work.moving_rectangles_tested;
  }
};

// Counts from zero on a copy, so that the original's are left as they were.
Answers answers_of(CollisionChecker checker, const std::vector<Segment>& queries) {
  checker.reset_collision_checks();
  Answers answers;
  for (const Segment& s : queries) {
    answers.free.push_back(checker.is_free(s.source));
    answers.free.push_back(checker.is_free(s));
    const auto contact = checker.first_contact(s);
    answers.first_obstacle.push_back(contact ? contact->obstacle : replan::geometry::map_boundary_id - 1);
    answers.first_parameter.push_back(contact ? contact->parameter : -1);
  }
  answers.collision_checks = checker.collision_checks();
  answers.work = checker.collision_work();
  return answers;
}

CollisionChecker checker_of(const Map& map, std::size_t first, std::size_t end) {
  CollisionChecker checker(map.bounds, map.robot_half_size);
  for (std::size_t i = first; i < end; ++i) checker.add_static(map.obstacles[i]);
  return checker;
}

}  // namespace

// Copies share the static index until one of them inserts; every checker must still answer
// as one built from scratch with the same obstacles.
TEST_CASE("a copied checker answers as the original and a fresh build; inserting into either leaves the other",
          "[collision][copy]") {
  const Map map = random_map(21, 600, 2, 1);
  const std::size_t half = map.obstacles.size() / 2;
  const CollisionChecker all = checker_of(map, 0, map.obstacles.size());
  replan::testing::SegmentCases cases({{-10, -10}, {810, 610}}, inflated_boxes(all), 9);
  std::vector<Segment> queries;
  for (int i = 0; i < 3000; ++i) queries.push_back(cases.next());
  const Answers first_half = answers_of(checker_of(map, 0, half), queries);
  const Answers both_halves = answers_of(all, queries);
  REQUIRE_FALSE(first_half == both_halves);

  SECTION("a copy, then inserting into the copy") {
    const CollisionChecker original = checker_of(map, 0, half);
    CollisionChecker copy = original;
    CHECK(answers_of(copy, queries) == first_half);
    for (std::size_t i = half; i < map.obstacles.size(); ++i) copy.add_static(map.obstacles[i]);
    CHECK(answers_of(copy, queries) == both_halves);
    CHECK(copy.static_obstacles().size() == map.obstacles.size());
    CHECK(answers_of(original, queries) == first_half);
    CHECK(original.static_obstacles().size() == half);
  }
  SECTION("a copy, then inserting into the original") {
    CollisionChecker original = checker_of(map, 0, half);
    const CollisionChecker copy = original;
    for (std::size_t i = half; i < map.obstacles.size(); ++i) original.add_static(map.obstacles[i]);
    CHECK(answers_of(original, queries) == both_halves);
    CHECK(answers_of(copy, queries) == first_half);
    CHECK(copy.static_obstacles().size() == half);
  }
  SECTION("an assigned copy, then inserting into each, and a copy of a copy") {
    CollisionChecker original = checker_of(map, 0, half);
    CollisionChecker assigned = all;
    assigned = original;
    const CollisionChecker copy_of_copy = assigned;
    for (std::size_t i = half; i < map.obstacles.size(); ++i) {
      assigned.add_static(map.obstacles[i]);
      original.add_static(map.obstacles[i]);
    }
    CHECK(answers_of(assigned, queries) == both_halves);
    CHECK(answers_of(original, queries) == both_halves);
    CHECK(answers_of(copy_of_copy, queries) == first_half);
  }
}

TEST_CASE("a copy starts with the original's counts and counts apart from it", "[collision][copy]") {
  const CollisionChecker original = unit_world();
  original.is_free(Point{1, 1});
  original.is_free(Segment{{1, 1}, {30, 30}});
  const CollisionWork before = original.collision_work();
  const CollisionChecker copy = original;
  CHECK(copy.collision_checks() == 2);
  CHECK(copy.collision_work().cells_walked == before.cells_walked);
  CHECK(copy.collision_work().static_rectangles_tested == before.static_rectangles_tested);
  copy.first_contact(Segment{{1, 1}, {30, 30}});
  CHECK(copy.collision_checks() == 3);
  CHECK(original.collision_checks() == 2);
  CHECK(original.collision_work().cells_walked == before.cells_walked);
  CHECK(original.collision_work().static_rectangles_tested == before.static_rectangles_tested);
}

TEST_CASE("a moved-from static index still answers, as its copies share storage", "[collision][copy]") {
  StaticObstacleIndex index({{0, 0}, {100, 100}}, 10);
  index.insert(1, {{10, 10}, {20, 20}});
  const StaticObstacleIndex moved = std::move(index);
  CollisionWork work;
  CHECK(moved.size() == 1);
  CHECK(index.size() == 1);  // NOLINT(bugprone-use-after-move): the point of the test
  CHECK_FALSE(index.is_free(Point{15, 15}, work));
  index.insert(2, {{50, 50}, {60, 60}});
  CHECK(moved.size() == 1);
  CHECK(moved.is_free(Point{55, 55}, work));
  CHECK_FALSE(index.is_free(Point{55, 55}, work));
}

TEST_CASE("moving obstacles set in a copy stay out of the original, which counts its moving grid's cell still",
          "[collision][copy]") {
  const CollisionChecker original = unit_world();
  CollisionChecker copy = original;
  copy.set_moving(9, {{50, 50}, {52, 52}});
  CHECK_FALSE(copy.is_free(Point{51, 51}));
  CHECK(original.is_free(Point{51, 51}));
  // One cell of the static grid and one of the moving grid, which holds no obstacle yet.
  CHECK(original.collision_work().cells_walked == 2);
  CHECK(original.collision_work().moving_rectangles_tested == 0);
  CHECK(copy.collision_work().moving_rectangles_tested == 1);
}
