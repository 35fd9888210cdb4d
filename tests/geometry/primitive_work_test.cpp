// The primitive work behind C.C. and N.N., counted by hand on a tiny map: a 100 x 100 map,
// point robot, 10-unit cells (10 x 10 of them), one static square [20, 30]^2 (filed under
// columns 2-3, rows 2-3) and one moving square [60, 70]^2 (columns 6-7, rows 6-7).
#include <catch2/catch.hpp>
#include <vector>

#include "geometry/collision/collision_checker.h"
#include "geometry/nearest/nearest_neighbors.h"
#include "planners/core/budget.h"

using namespace replan::geometry;

namespace {

CollisionChecker tiny_world() {
  CollisionChecker checker({{0, 0}, {100, 100}}, 0, 10);
  checker.add_static({3, {{20, 20}, {30, 30}}, ObstacleKind::static_obstacle});
  checker.set_moving(7, {{60, 60}, {70, 70}});
  return checker;
}

struct Counts {
  std::uint64_t cells, statics, moving;
  bool operator==(const Counts&) const = default;
};

// The work one query adds.
template <class Query>
Counts work_of(const CollisionChecker& checker, Query&& query) {
  const CollisionWork before = checker.collision_work();
  query();
  const CollisionWork& after = checker.collision_work();
  return {after.cells_walked - before.cells_walked, after.static_rectangles_tested - before.static_rectangles_tested,
          after.moving_rectangles_tested - before.moving_rectangles_tested};
}

}  // namespace

TEST_CASE("point queries read one cell per grid and test the rectangles filed there", "[collision][work]") {
  const CollisionChecker checker = tiny_world();
  // Inside the static square: its cell (2, 2) holds it; the moving grid is never asked.
  CHECK(work_of(checker, [&] { CHECK_FALSE(checker.is_free(Point{25, 25})); }) == Counts{1, 1, 0});
  // Free: cell (5, 5) of both grids, both empty.
  CHECK(work_of(checker, [&] { CHECK(checker.is_free(Point{55, 55})); }) == Counts{2, 0, 0});
  // Inside the moving square: the static cell (6, 6) is empty, the moving one holds it.
  CHECK(work_of(checker, [&] { CHECK_FALSE(checker.is_free(Point{65, 65})); }) == Counts{2, 0, 1});
  // On the map's edge: refused by the bounds before any grid is read.
  CHECK(work_of(checker, [&] { CHECK_FALSE(checker.is_free(Point{0, 50})); }) == Counts{0, 0, 0});
}

TEST_CASE("segment queries count the cells walked and each candidate tested", "[collision][work]") {
  const CollisionChecker checker = tiny_world();
  // Row 0, columns 0 to 4, in both grids: 10 cells, nothing filed there.
  CHECK(work_of(checker, [&] { CHECK(checker.is_free(Segment{{5, 5}, {45, 5}})); }) == Counts{10, 0, 0});
  CHECK(work_of(checker, [&] {
          CHECK(checker.is_free(Segment{{5, 5}, {45, 5}}, ObstacleScope::static_only));
        }) == Counts{5, 0, 0});
  // Row 2 from column 0: cells (0, 2), (1, 2), then (2, 2) holds the square, which the
  // segment meets; the walk stops there and the moving grid is never asked.
  CHECK(work_of(checker, [&] { CHECK_FALSE(checker.is_free(Segment{{5, 25}, {45, 25}})); }) == Counts{3, 0 + 1, 0});
  // A diagonal over rows 0 and 1: row 0 spans x in [5, 15] (columns 0-1), row 1 x in
  // [15, 25] (columns 1-2), each widened by a column and cut to the box's columns 0-2:
  // three cells a row, six per grid.
  CHECK(work_of(checker, [&] { CHECK(checker.is_free(Segment{{5, 5}, {25, 15}})); }) == Counts{12, 0, 0});
}

TEST_CASE("first_contact stops its moving walk once the contact is nearer than any cell left", "[collision][work]") {
  const CollisionChecker checker = tiny_world();
  // x = 65 upward from y = 5: column 6, rows 0 to 9. The static walk finds nothing and
  // reads all 10 cells. The moving walk meets the square in row 6 (entry at y = 60,
  // t = 55/90); the next row lies beyond the middle of row 6 (y = 65, t = 60/90), so it
  // stops after 7 cells, one square tested.
  const Segment up{{65, 5}, {65, 95}};
  std::optional<Contact> contact;
  CHECK(work_of(checker, [&] { contact = checker.first_contact(up); }) == Counts{17, 0, 1});
  REQUIRE(contact);
  CHECK(contact->obstacle == 7);
  CHECK(contact->parameter == Approx(55.0 / 90));
  // Counting is beside C.C., which still counts one per query.
  CHECK(checker.collision_checks() == 1);
}

TEST_CASE("look-ups count the points whose distance they compute", "[nearest][work]") {
  for (const auto kind : {NearestNeighborsKind::brute_force, NearestNeighborsKind::kd_tree,
                          NearestNeighborsKind::logarithmic, NearestNeighborsKind::bucket_grid}) {
    INFO(to_string(kind));
    LookupCounter counter;
    const auto index = make_nearest_neighbors(kind, counter);
    CHECK(counter.points_visited == 0);
    // Three points: too few for any index to prune (one leaf, one bucket, one cell).
    index->insert(0, {0, 0});
    index->insert(1, {10, 0});
    index->insert(2, {0, 10});
    CHECK(index->nearest({9, 1}) == 1);
    CHECK(counter.points_visited == 3);
    std::vector<std::size_t> near;
    index->within_radius({0, 0}, 10, near);
    CHECK(near == std::vector<std::size_t>{0, 1, 2});
    CHECK(counter.points_visited == 6);
    CHECK(counter.lookups == 2);
  }
}

TEST_CASE("a brute-force look-up visits every point, the trees prune", "[nearest][work]") {
  for (const auto kind : {NearestNeighborsKind::brute_force, NearestNeighborsKind::logarithmic}) {
    LookupCounter counter;
    const auto index = make_nearest_neighbors(kind, counter);
    for (std::size_t i = 0; i < 1000; ++i) index->insert(i, {static_cast<double>(i % 40), static_cast<double>(i / 40)});
    CHECK(index->nearest({3.2, 7.1}) == 7 * 40 + 3);
    if (kind == NearestNeighborsKind::brute_force) {
      CHECK(counter.points_visited == 1000);
    } else {
      CHECK(counter.points_visited < 200);
    }
  }
}

TEST_CASE("a budget weighing primitives is exhausted exactly when their weighted sum reaches it", "[budget][work]") {
  const CollisionChecker checker = tiny_world();
  LookupCounter lookups;
  const auto index = make_nearest_neighbors(NearestNeighborsKind::brute_force, lookups);
  index->insert(0, {0, 0});
  index->insert(1, {10, 0});
  index->insert(2, {0, 10});
  // 2 a cell, 3 a rectangle, 5 a point; checks and look-ups themselves free.
  const replan::planners::WorkWeights weights{
      .collision_check = 0, .lookup = 0, .cell_walked = 2, .rectangle_tested = 3, .point_visited = 5};
  const auto budget = replan::planners::Budget::of_work(88, checker, lookups, weights);
  const auto wider = replan::planners::Budget::of_work(88.5, checker, lookups, weights);
  const auto today = replan::planners::Budget::of_work(1e9, checker, lookups);
  checker.is_free(Segment{{5, 5}, {45, 5}});  // 10 cells: 20
  CHECK(budget.spent() == 20);
  checker.is_free(Segment{{5, 25}, {45, 25}});        // 3 cells, 1 rectangle: 9
  checker.first_contact(Segment{{65, 5}, {65, 95}});  // 17 cells, 1 rectangle: 37
  index->nearest({9, 1});                             // 3 points: 15
  CHECK(budget.spent() == 81);
  CHECK_FALSE(budget.exhausted());
  checker.is_free(Point{65, 65});  // 2 cells, 1 rectangle: 7
  CHECK(budget.spent() == 88);
  CHECK(budget.exhausted());
  CHECK_FALSE(wider.exhausted());
  // Today's weights see 4 checks and 1 look-up, whatever they did.
  CHECK(today.spent() == 5);
}
