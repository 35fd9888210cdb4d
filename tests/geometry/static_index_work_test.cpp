// The static index's answers and counted work against a from-scratch recomputation of
// their definition (collision_work.h): each box filed in a plain list per cell, the cells
// taken in the order UniformGrid::walk visits them, every box of a visited cell counted;
// is_free stops at the first box met, first_contact after the first cell beyond which no
// unvisited box can enter before the best so far. The index scans a row's cells as one run
// and skips boxes that cannot come first, so it must report exactly this work.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstring>
#include <optional>
#include <random>
#include <vector>

#include "benchmarks/rrt_segments.h"
#include "geometry/collision/collision_checker.h"
#include "geometry/exact/segment_box.h"
#include "geometry/maps/map_reader.h"
#include "support/segment_cases.h"

using namespace replan::geometry;

namespace {

struct Reference {
  Reference(const CollisionChecker& checker, double cell_size)
      : grid(checker.map_bounds(), cell_size), cells(grid.cell_count()) {
    for (const IndexedBox& b : checker.static_obstacles().boxes()) {
      grid.for_each_cell(grid.cells_of(b.box), [&](std::size_t cell) { cells[cell].push_back(b); });
    }
  }

  bool is_free(const Segment& s, CollisionWork& work) const {
    return !grid.walk(
        s,
        [&](std::size_t cell) {
          ++work.cells_walked;
          for (const IndexedBox& b : cells[cell]) {
            ++work.static_rectangles_tested;
            if (do_intersect(s, b.box)) return true;
          }
          return false;
        },
        [](double) { return false; });
  }

  std::optional<Contact> first_contact(const Segment& s, CollisionWork& work) const {
    std::optional<Contact> first;
    grid.walk(
        s,
        [&](std::size_t cell) {
          ++work.cells_walked;
          for (const IndexedBox& b : cells[cell]) {
            ++work.static_rectangles_tested;
            if (!do_intersect(s, b.box)) continue;
            const double t = entry_parameter(s, b.box);
            keep_first(first, {b.id, t, point_at(s, t)});
          }
          return false;
        },
        [&](double bound) { return first && first->parameter + entry_order_tolerance < bound; });
    return first;
  }

  UniformGrid grid;
  std::vector<std::vector<IndexedBox>> cells;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same(const std::optional<Contact>& a, const std::optional<Contact>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->obstacle == b->obstacle && same_bits(a->parameter, b->parameter) &&
                same_bits(a->point.x, b->point.x) && same_bits(a->point.y, b->point.y));
}

bool same(const CollisionWork& a, const CollisionWork& b) {
  return a.cells_walked == b.cells_walked && a.static_rectangles_tested == b.static_rectangles_tested;
}

enum class Insertion { in_id_order, in_reverse };

// Queries on which the index and the reference differ in answer, contact or counted work.
std::size_t disagreements(const CollisionChecker& checker, const Reference& reference,
                          const std::vector<Segment>& segments) {
  std::size_t wrong = 0;
  for (const Segment& s : segments) {
    CollisionWork index_work, reference_work;
    wrong += checker.static_obstacles().is_free(s, index_work) != reference.is_free(s, reference_work);
    wrong += !same(index_work, reference_work);
    CollisionWork index_contact_work, reference_contact_work;
    wrong += !same(checker.static_obstacles().first_contact(s, index_contact_work),
                   reference.first_contact(s, reference_contact_work));
    wrong += !same(index_contact_work, reference_contact_work);
  }
  return wrong;
}

// Disagreements on RRT-sized motions and on segments aimed at corners and edges. Inserted
// in reverse, a cell lists greater ids first, so ties at the same entry must be settled by
// id, not by the order the boxes come in.
std::size_t disagreements(const char* map_name, double cell_size, Insertion insertion) {
  const Map map = read_map(std::string(REPLAN_SOURCE_DIR "/data/maps/") + map_name);
  CollisionChecker checker(map.bounds, map.robot_half_size, cell_size);
  if (insertion == Insertion::in_id_order) {
    for (const Obstacle& obstacle : map.obstacles) checker.add_static(obstacle);
  } else {
    for (auto obstacle = map.obstacles.rbegin(); obstacle != map.obstacles.rend(); ++obstacle) {
      checker.add_static(*obstacle);
    }
  }
  const Reference reference(checker, cell_size);
  std::vector<Box> boxes;
  for (const IndexedBox& b : checker.static_obstacles().boxes()) boxes.push_back(b.box);
  replan::testing::SegmentCases cases({{-10, -10}, {map.bounds.max.x + 10, map.bounds.max.y + 10}}, boxes, 21);
  std::vector<Segment> segments = replan::benchmarks::rrt_segments(map.bounds);
  for (int i = 0; i < 4000; ++i) segments.push_back(cases.next());
  return disagreements(checker, reference, segments);
}

// Disagreements on a 10 x 10 grid of 16-unit cells holding boxes with integer corners,
// inserted in a random order under shuffled ids: wide and tall boxes spanning many cells
// (filed in many cells, so a walk meets each again in the next column and the next row),
// stacks of thin strips, and pairs with a common near side (ties at one entry parameter,
// settled by id). Segments join lattice points, so they run through cell corners and
// along cell edges, touch box corners, and may have zero length.
std::size_t disagreements_on_lattice_boxes(std::uint64_t seed) {
  constexpr double cell_size = 16;
  CollisionChecker checker({{0, 0}, {160, 160}}, 0, cell_size);
  std::mt19937_64 random(seed);
  const auto coordinate = [&](int low, int high) {
    return static_cast<double>(std::uniform_int_distribution<int>(low, high)(random));
  };
  std::vector<Box> boxes;
  for (int i = 0; i < 12; ++i) {
    const double x = coordinate(0, 150), y = coordinate(0, 150);
    boxes.push_back({{x, y}, {x + coordinate(0, 90), y + coordinate(0, 70)}});
  }
  for (int strip = 0; strip < 10; ++strip) {
    const double y = 60 + 3 * strip;
    boxes.push_back({{coordinate(20, 60), y}, {coordinate(80, 140), y + coordinate(1, 2)}});
  }
  for (int i = 0; i < 6; ++i) {
    const Box& b = boxes[static_cast<std::size_t>(i)];
    boxes.push_back({b.min, {b.max.x + coordinate(0, 20), b.max.y + coordinate(0, 20)}});
  }
  std::vector<ObstacleId> ids(boxes.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<ObstacleId>(3 * i + 1);
  std::shuffle(ids.begin(), ids.end(), random);
  for (std::size_t i = 0; i < boxes.size(); ++i) checker.add_static({ids[i], boxes[i]});
  const Reference reference(checker, cell_size);
  const auto lattice_point = [&] { return Point{coordinate(-4, 164), coordinate(-4, 164)}; };
  std::vector<Segment> segments;
  for (int i = 0; i < 3000; ++i) {
    const Point source = lattice_point();
    Point target = lattice_point();
    if (i % 4 == 1) target.x = source.x;  // vertical, often along a cell edge
    if (i % 4 == 2) target.y = source.y;  // horizontal, often along a cell edge
    if (i % 50 == 3) target = source;
    segments.push_back({source, target});
  }
  return disagreements(checker, reference, segments);
}

}  // namespace

TEST_CASE("the static index answers and counts as its definition on boxes spanning many cells, stacked and tied",
          "[collision][work]") {
  for (const std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8}) {
    INFO("seed " << seed);
    CHECK(disagreements_on_lattice_boxes(seed) == 0);
  }
}

TEST_CASE("the static index counts the work its definition gives, and answers alike", "[collision][work]") {
  for (const char* map_name : {"800.rmap", "office.rmap"}) {
    for (const double cell_size : {16.0, 5.0, 40.0}) {
      INFO(map_name << ", cell size " << cell_size);
      CHECK(disagreements(map_name, cell_size, Insertion::in_id_order) == 0);
    }
  }
  CHECK(disagreements("800.rmap", 16.0, Insertion::in_reverse) == 0);
}
