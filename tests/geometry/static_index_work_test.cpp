// The static index's answers and counted work against a from-scratch recomputation of
// their definition (collision_work.h): each box filed in a plain list per cell, the cells
// taken in the order UniformGrid::walk visits them, every box of a visited cell counted;
// is_free stops at the first box met, first_contact after the first cell beyond which no
// unvisited box can enter before the best so far. The index scans a row's cells as one run
// and skips boxes that cannot come first, so it must report exactly this work.
#include <catch2/catch.hpp>
#include <cstring>
#include <optional>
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

}  // namespace

TEST_CASE("the static index counts the work its definition gives, and answers alike", "[collision][work]") {
  for (const char* map_name : {"800.rmap", "office.rmap"}) {
    for (const double cell_size : {16.0, 5.0, 40.0}) {
      INFO(map_name << ", cell size " << cell_size);
      CHECK(disagreements(map_name, cell_size, Insertion::in_id_order) == 0);
    }
  }
  CHECK(disagreements("800.rmap", 16.0, Insertion::in_reverse) == 0);
}
