// Every nearest-neighbour index against a linear scan over a std::map, through long random
// sequences of insertions, removals and queries, and against hand-worked cases.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "geometry/nearest/brute_force_nearest.h"
#include "geometry/nearest/bucket_grid_nearest.h"
#include "geometry/nearest/kd_tree_nearest.h"
#include "geometry/nearest/logarithmic_nearest.h"
#include "geometry/nearest/nearest_neighbors.h"

using namespace replan::geometry;

namespace {

constexpr NearestNeighborsKind all_kinds[] = {NearestNeighborsKind::brute_force, NearestNeighborsKind::kd_tree,
                                              NearestNeighborsKind::logarithmic, NearestNeighborsKind::bucket_grid};

double squared_distance(Point a, Point b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// The specification, written as plainly as possible.
class Reference {
 public:
  void insert(std::size_t id, Point point) { points_.emplace(id, point); }
  void remove(std::size_t id) { points_.erase(id); }
  std::size_t size() const { return points_.size(); }
  Point point(std::size_t id) const { return points_.at(id); }

  std::optional<std::size_t> nearest(Point query) const {
    std::optional<std::size_t> nearest_id;
    double nearest_squared_distance = 0;
    for (const auto& [id, point] : points_) {  // ascending ids: strict < keeps the smallest
      const double d = squared_distance(point, query);
      if (!nearest_id || d < nearest_squared_distance) {
        nearest_id = id;
        nearest_squared_distance = d;
      }
    }
    return nearest_id;
  }

  std::vector<std::size_t> within(Point query, double radius) const {
    std::vector<std::size_t> ids;
    if (!(radius >= 0)) return ids;
    for (const auto& [id, point] : points_) {
      if (squared_distance(point, query) <= radius * radius) ids.push_back(id);
    }
    return ids;
  }

 private:
  std::map<std::size_t, Point> points_;
};

enum class Layout {
  uniform,    // arbitrary doubles over an 800 x 600 map
  grid,       // small integers: many duplicate points and many exact ties
  clustered,  // tight clusters, exact copies of earlier points, far outliers
};

std::string to_string(Layout layout) {
  switch (layout) {
    case Layout::uniform:
      return "uniform";
    case Layout::grid:
      return "grid";
    case Layout::clustered:
      return "clustered";
  }
  return "unknown";
}

class PointSource {
 public:
  PointSource(Layout layout, std::uint64_t seed) : layout_(layout), random_(seed) {
    std::uniform_real_distribution<double> x(0, 800), y(0, 600);
    for (auto& center : centers_) center = {x(random_), y(random_)};
  }

  Point item(const Reference& reference, const std::vector<std::size_t>& live_ids) {
    if (layout_ == Layout::clustered && !live_ids.empty() && chance(0.1)) {
      return reference.point(live_ids[index(live_ids.size())]);
    }
    return query();
  }

  // Queries come from the same distribution as items, so they land on items and on ties.
  Point query() {
    switch (layout_) {
      case Layout::uniform:
        return {real(0, 800), real(0, 600)};
      case Layout::grid:
        // Half-integers as well, equidistant from pairs and quadruples of grid points.
        return {static_cast<double>(index(41)) / 2, static_cast<double>(index(41)) / 2};
      case Layout::clustered:
        if (chance(0.02)) return {real(-1e6, 1e6), real(-1e6, 1e6)};
        const Point center = centers_[index(centers_.size())];
        std::normal_distribution<double> offset(0, 0.5);
        return {center.x + offset(random_), center.y + offset(random_)};
    }
    return {};
  }

  bool chance(double probability) { return std::bernoulli_distribution(probability)(random_); }
  std::size_t index(std::size_t count) { return std::uniform_int_distribution<std::size_t>(0, count - 1)(random_); }
  double real(double low, double high) { return std::uniform_real_distribution<double>(low, high)(random_); }

 private:
  Layout layout_;
  std::mt19937_64 random_;
  std::array<Point, 5> centers_;
};

void require_same_queries(const NearestNeighbors& index, const Reference& reference, LookupCounter& counter,
                          Point query, double radius) {
  const std::uint64_t lookups = counter.lookups;
  REQUIRE(index.nearest(query) == reference.nearest(query));
  std::vector<std::size_t> found{12345};  // stale contents must be replaced
  index.within_radius(query, radius, found);
  REQUIRE(found == reference.within(query, radius));
  REQUIRE(counter.lookups == lookups + 2);
}

// Runs of one kind of operation, as a planner does: grow, query, prune a branch. Runs
// also let CGAL's kd-tree, rebuilt by the first query after insertions, finish in time.
void run_random_sequence(NearestNeighborsKind kind, Layout layout, std::uint64_t seed, std::size_t operations,
                         std::size_t typical_size) {
  INFO("index " << to_string(kind) << ", layout " << to_string(layout) << ", seed " << seed);
  LookupCounter counter;
  const auto index = make_nearest_neighbors(kind, counter);
  Reference reference;
  PointSource source(layout, seed);
  std::vector<std::size_t> live_ids;
  std::vector<std::size_t> removed_ids;
  std::size_t next_id = 0;
  const double radius_scale = layout == Layout::uniform ? 60 : 2;

  std::size_t done = 0;
  while (done < operations) {
    const double grow = live_ids.size() < typical_size ? 0.45 : 0.25;
    const double roll = source.real(0, 1);
    const std::size_t run = 1 + source.index(40);
    INFO("operation " << done << ", size " << live_ids.size());
    for (std::size_t step = 0; step < run; ++step, ++done) {
      if (roll < grow) {
        std::size_t id = next_id;
        if (!removed_ids.empty() && source.chance(0.3)) {  // ids come back, as in DRRT
          const std::size_t at = source.index(removed_ids.size());
          id = removed_ids[at];
          removed_ids[at] = removed_ids.back();
          removed_ids.pop_back();
        } else {
          ++next_id;
        }
        const Point point = source.item(reference, live_ids);
        index->insert(id, point);
        reference.insert(id, point);
        live_ids.push_back(id);
      } else if (roll < 0.6) {
        if (live_ids.empty()) continue;
        const std::size_t at = source.index(live_ids.size());
        const std::size_t id = live_ids[at];
        live_ids[at] = live_ids.back();
        live_ids.pop_back();
        index->remove(id);
        reference.remove(id);
        removed_ids.push_back(id);
      } else if (roll < 0.995) {
        require_same_queries(*index, reference, counter, source.query(), source.real(0, radius_scale));
      } else {
        // Remove everything, then the sequence grows it back.
        for (const std::size_t id : live_ids) {
          index->remove(id);
          reference.remove(id);
          removed_ids.push_back(id);
        }
        live_ids.clear();
        require_same_queries(*index, reference, counter, source.query(), 1e9);
      }
      REQUIRE(index->size() == reference.size());
    }
  }
}

}  // namespace

TEST_CASE("nearest-neighbour kinds have names and a factory", "[nearest]") {
  for (const auto kind : all_kinds) {
    REQUIRE(parse_nearest_neighbors_kind(to_string(kind)) == kind);
  }
  CHECK(to_string(NearestNeighborsKind::brute_force) == "brute-force");
  CHECK(to_string(NearestNeighborsKind::kd_tree) == "kd-tree");
  CHECK(to_string(NearestNeighborsKind::logarithmic) == "logarithmic");
  CHECK(to_string(NearestNeighborsKind::bucket_grid) == "bucket-grid");
  CHECK_FALSE(parse_nearest_neighbors_kind("kdtree"));
  CHECK_FALSE(parse_nearest_neighbors_kind(""));

  LookupCounter counter;
  CHECK(dynamic_cast<BruteForceNearest*>(make_nearest_neighbors(NearestNeighborsKind::brute_force, counter).get()));
  CHECK(dynamic_cast<KdTreeNearest*>(make_nearest_neighbors(NearestNeighborsKind::kd_tree, counter).get()));
  CHECK(dynamic_cast<LogarithmicNearest*>(make_nearest_neighbors(NearestNeighborsKind::logarithmic, counter).get()));
  CHECK(dynamic_cast<BucketGridNearest*>(make_nearest_neighbors(NearestNeighborsKind::bucket_grid, counter).get()));
}

TEST_CASE("an empty index finds nothing", "[nearest]") {
  LookupCounter counter;
  for (const auto kind : all_kinds) {
    INFO(to_string(kind));
    const auto index = make_nearest_neighbors(kind, counter);
    CHECK(index->empty());
    CHECK_FALSE(index->nearest({1, 2}));
    std::vector<std::size_t> found{7};
    index->within_radius({1, 2}, 1e300, found);
    CHECK(found.empty());
  }
}

TEST_CASE("nearest breaks ties by the smallest id", "[nearest]") {
  LookupCounter counter;
  for (const auto kind : all_kinds) {
    INFO(to_string(kind));
    const auto index = make_nearest_neighbors(kind, counter);
    // Four points at distance 5 from the origin, inserted with the smallest id neither
    // first nor last; then a duplicate of one of them with a smaller id still.
    index->insert(30, {3, 4});
    index->insert(20, {-4, 3});
    index->insert(40, {0, -5});
    index->insert(25, {5, 0});
    index->insert(50, {6, 0});
    CHECK(index->nearest({0, 0}) == 20u);
    index->insert(10, {0, -5});
    CHECK(index->nearest({0, 0}) == 10u);
    CHECK(index->nearest({0, -5}) == 10u);
    index->remove(10);
    CHECK(index->nearest({0, -5}) == 40u);
    CHECK(index->nearest({0, 0}) == 20u);
    CHECK(index->nearest({5.4, 0}) == 25u);
    CHECK(index->nearest({5.6, 0}) == 50u);
  }
}

// The twelve lattice points at distance 5 from the origin, spread over a full block of 64
// points and through the trees of the logarithmic method, with ids that do not follow the
// order of insertion; as many filler points at distance 6 or more keep them company.
TEST_CASE("ties at equal distance resolve to the smallest id across blocks and trees", "[nearest]") {
  constexpr std::array<Point, 12> circle{
      {{3, 4}, {-4, 3}, {0, -5}, {5, 0}, {-3, -4}, {4, -3}, {0, 5}, {-5, 0}, {4, 3}, {-3, 4}, {3, -4}, {-4, -3}}};
  constexpr std::array<std::size_t, 12> ids{77, 31, 90, 12, 58, 403, 250, 19, 64, 300, 145, 7};
  LookupCounter counter;
  for (const auto kind : all_kinds) {
    for (const std::size_t fillers : {0, 51, 52, 116, 500}) {
      INFO(to_string(kind) << ", " << fillers << " fillers");
      const auto index = make_nearest_neighbors(kind, counter);
      for (std::size_t i = 0; i < circle.size(); ++i) index->insert(ids[i], circle[i]);
      for (std::size_t i = 0; i < fillers; ++i) {
        const double angle = static_cast<double>(i);
        index->insert(1000 + i, {(6 + angle / 100) * std::cos(angle), (6 + angle / 100) * std::sin(angle)});
      }
      // Ids 7, 12, 19 in turn are the smallest of those left.
      CHECK(index->nearest({0, 0}) == 7u);
      index->remove(7);
      CHECK(index->nearest({0, 0}) == 12u);
      index->remove(12);
      CHECK(index->nearest({0, 0}) == 19u);
      index->insert(5, {0, 5});  // a duplicate of id 250's point, with a smaller id
      CHECK(index->nearest({0, 0}) == 5u);
      CHECK(index->nearest({0, 5.25}) == 5u);
    }
  }
}

// Coordinates near 1e200 make every squared distance overflow to infinity: all points are
// then equally far, and the smallest id wins, as a scan with `<` finds.
TEST_CASE("squared distances that overflow still pick the smallest id", "[nearest]") {
  LookupCounter counter;
  for (const auto kind : all_kinds) {
    for (const std::size_t count : {3, 64, 65, 200}) {
      INFO(to_string(kind) << ", " << count << " points");
      const auto index = make_nearest_neighbors(kind, counter);
      for (std::size_t i = 0; i < count; ++i) {
        const double side = i % 2 == 0 ? 1e200 : -1e200;
        index->insert(count + 10 - i, {side, side * static_cast<double>(i % 5)});
      }
      CHECK(index->nearest({0, 0}) == 11u);
    }
  }
}

TEST_CASE("within_radius is a closed disc, sorted by id", "[nearest]") {
  LookupCounter counter;
  for (const auto kind : all_kinds) {
    INFO(to_string(kind));
    const auto index = make_nearest_neighbors(kind, counter);
    index->insert(9, {3, 4});
    index->insert(2, {0, 0});
    index->insert(5, {0, 5.000001});
    index->insert(7, {-3, -4});
    std::vector<std::size_t> found;
    index->within_radius({0, 0}, 5, found);
    CHECK(found == std::vector<std::size_t>{2, 7, 9});
    index->within_radius({0, 0}, 0, found);
    CHECK(found == std::vector<std::size_t>{2});
    index->within_radius({3, 4}, 0, found);
    CHECK(found == std::vector<std::size_t>{9});
    index->within_radius({0, 0}, std::numeric_limits<double>::infinity(), found);
    CHECK(found == std::vector<std::size_t>{2, 5, 7, 9});
    index->within_radius({0, 0}, -1, found);
    CHECK(found.empty());
    found = {1};
    index->within_radius({0, 0}, std::numeric_limits<double>::quiet_NaN(), found);
    CHECK(found.empty());
  }
}

TEST_CASE("misuse of ids throws and changes nothing", "[nearest]") {
  LookupCounter counter;
  for (const auto kind : all_kinds) {
    INFO(to_string(kind));
    const auto index = make_nearest_neighbors(kind, counter);
    index->insert(1, {0, 0});
    index->insert(2, {10, 0});
    CHECK_THROWS_AS(index->remove(3), std::invalid_argument);
    CHECK_THROWS_AS(index->insert(2, {1, 0}), std::invalid_argument);
    CHECK(index->size() == 2);
    CHECK(index->nearest({9, 0}) == 2u);
    CHECK(index->nearest({1, 0}) == 1u);
    index->remove(2);
    CHECK_THROWS_AS(index->remove(2), std::invalid_argument);
    CHECK(index->size() == 1);
    CHECK(index->nearest({9, 0}) == 1u);
  }
}

// Ids are the caller's: dense ones from 0, as planners give, and huge ones alike (but for
// the bucket grid, whose table of ids is as long as the largest).
TEST_CASE("ids far apart, up to the largest, are kept apart", "[nearest]") {
  constexpr std::size_t huge = std::numeric_limits<std::size_t>::max();
  const std::vector<std::size_t> ids = {0, 5, (1u << 20) - 1, 1u << 20, (1u << 20) + 1, huge / 2, huge - 1, huge};
  LookupCounter counter;
  for (const auto kind : all_kinds) {
    if (kind == NearestNeighborsKind::bucket_grid) continue;
    INFO(to_string(kind));
    const auto index = make_nearest_neighbors(kind, counter);
    // Enough points for trees, each far id among them at a point of its own.
    std::vector<IdentifiedPoint> items;
    for (std::size_t i = 0; i < 200; ++i) items.push_back({1000 + i, {static_cast<double>(i), 100}});
    for (std::size_t i = 0; i < ids.size(); ++i) items.push_back({ids[i], {static_cast<double>(i), 0}});
    index->insert_many(items);
    CHECK(index->size() == items.size());
    for (std::size_t i = 0; i < ids.size(); ++i) CHECK(index->nearest({static_cast<double>(i), -1}) == ids[i]);
    // A repeated far id is refused, and the refused batch leaves no id behind.
    const std::vector<IdentifiedPoint> repeated = {{7, {0, 50}}, {huge - 2, {1, 50}}, {huge, {2, 50}}};
    CHECK_THROWS_AS(index->insert_many(repeated), std::invalid_argument);
    CHECK_THROWS_AS(index->remove(huge - 2), std::invalid_argument);
    CHECK_THROWS_AS(index->remove(7), std::invalid_argument);
    CHECK_THROWS_AS(index->remove((1u << 21) + 3), std::invalid_argument);
    CHECK(index->size() == items.size());
    for (const std::size_t id : ids) index->remove(id);
    for (const std::size_t id : ids) CHECK_THROWS_AS(index->remove(id), std::invalid_argument);
    CHECK(index->size() == 200);
    CHECK(index->nearest({3, -1}) == 1003u);
    index->insert(huge, {3, 0});
    CHECK(index->nearest({3, -1}) == huge);
  }
}

TEST_CASE("the look-up counter counts one per query and is shared", "[nearest]") {
  LookupCounter counter;
  std::vector<std::unique_ptr<NearestNeighbors>> indices;
  std::uint64_t expected = 0;
  for (const auto kind : all_kinds) {
    INFO(to_string(kind));
    indices.push_back(make_nearest_neighbors(kind, counter));  // all alive, one counter
    NearestNeighbors* const index = indices.back().get();
    CHECK(&index->counter() == &counter);
    for (std::size_t id = 0; id < 300; ++id) {
      index->insert(id, {static_cast<double>(id % 17), static_cast<double>(id / 17)});
    }
    index->remove(5);
    CHECK(counter.lookups == expected);  // updates are not look-ups

    std::vector<std::size_t> found;
    index->nearest({3, 3});
    index->nearest({-100, 3});
    index->within_radius({3, 3}, 100, found);  // many results, still one look-up
    index->within_radius({3, 3}, -1, found);   // no search at all, still one look-up
    expected += 4;
    CHECK(counter.lookups == expected);

    index->clear();
    CHECK(index->empty());
    CHECK(counter.lookups == expected);  // the count belongs to the planner
    index->nearest({3, 3});
    expected += 1;
    CHECK(counter.lookups == expected);
  }
}

TEST_CASE("removing everything and inserting again", "[nearest]") {
  for (const auto kind : all_kinds) {
    INFO(to_string(kind));
    LookupCounter counter;
    const auto index = make_nearest_neighbors(kind, counter);
    Reference reference;
    PointSource source(Layout::grid, 11);
    std::vector<std::size_t> ids(1000);
    for (std::size_t round = 0; round < 3; ++round) {
      INFO("round " << round);
      for (std::size_t i = 0; i < ids.size(); ++i) {
        ids[i] = i * 3 + round % 2;  // every other round brings back the same ids
        const Point point = source.query();
        index->insert(ids[i], point);
        reference.insert(ids[i], point);
      }
      require_same_queries(*index, reference, counter, source.query(), 3);
      std::shuffle(ids.begin(), ids.end(), std::mt19937_64(round));
      for (std::size_t i = 0; i < ids.size(); ++i) {
        index->remove(ids[i]);
        reference.remove(ids[i]);
        if (i % 97 == 0) require_same_queries(*index, reference, counter, source.query(), 3);
      }
      REQUIRE(index->empty());
      REQUIRE_FALSE(index->nearest({0, 0}));
      if (round == 1) index->clear();  // clearing an emptied index is harmless
    }
  }
}

TEST_CASE("clear empties the index, which then works as new", "[nearest]") {
  LookupCounter counter;
  for (const auto kind : all_kinds) {
    INFO(to_string(kind));
    const auto index = make_nearest_neighbors(kind, counter);
    for (std::size_t id = 0; id < 500; ++id) index->insert(id, {static_cast<double>(id), 0});
    index->remove(17);
    index->clear();
    CHECK(index->size() == 0);
    CHECK_FALSE(index->nearest({3, 0}));
    index->insert(3, {100, 100});
    CHECK(index->nearest({3, 0}) == 3u);
    CHECK(index->size() == 1);
  }
}

TEST_CASE("every index matches the reference through random sequences", "[nearest]") {
  for (const auto layout : {Layout::uniform, Layout::grid, Layout::clustered}) {
    // CGAL's kd-tree rebuilds itself after every run of insertions, so it gets less.
    run_random_sequence(NearestNeighborsKind::kd_tree, layout, 101, 15000, 600);
    run_random_sequence(NearestNeighborsKind::brute_force, layout, 202, 40000, 2000);
    run_random_sequence(NearestNeighborsKind::logarithmic, layout, 303, 80000, 3000);
    run_random_sequence(NearestNeighborsKind::logarithmic, layout, 304, 30000, 150);
    run_random_sequence(NearestNeighborsKind::bucket_grid, layout, 405, 80000, 3000);
    run_random_sequence(NearestNeighborsKind::bucket_grid, layout, 406, 30000, 150);
  }
}

// Bulk insertions of every size around the logarithmic method's buffer, between removals,
// into every index; and a bulk with a repeated id, which must leave the index unchanged.
TEST_CASE("insert_many answers as single insertions do", "[nearest]") {
  for (const auto kind : all_kinds) {
    for (const auto layout : {Layout::uniform, Layout::grid}) {
      INFO("index " << to_string(kind) << ", layout " << to_string(layout));
      LookupCounter counter;
      const auto index = make_nearest_neighbors(kind, counter);
      Reference reference;
      PointSource source(layout, 11);
      std::size_t next_id = 0;
      for (const std::size_t burst : {1, 63, 64, 65, 5, 200, 1, 900, 64, 3000, 10}) {
        std::vector<IdentifiedPoint> items;
        for (std::size_t i = 0; i < burst; ++i) items.push_back({next_id++, source.query()});
        index->insert_many(items);
        for (const IdentifiedPoint& item : items) reference.insert(item.id, item.point);
        for (std::size_t i = 0; i < burst; i += 3) {  // leaves tombstones in the new trees
          index->remove(items[i].id);
          reference.remove(items[i].id);
        }
        REQUIRE(index->size() == reference.size());
        for (int query = 0; query < 50; ++query) {
          require_same_queries(*index, reference, counter, source.query(), layout == Layout::grid ? 1.5 : 40);
        }
      }
      std::vector<IdentifiedPoint> repeated;
      for (std::size_t i = 0; i < 100; ++i) repeated.push_back({next_id + i, source.query()});
      repeated.push_back({next_id + 7, source.query()});
      REQUIRE_THROWS_AS(index->insert_many(repeated), std::invalid_argument);
      REQUIRE(index->size() == reference.size());
      const std::vector<IdentifiedPoint> present{{next_id + 500, source.query()}, {next_id - 2, source.query()}};
      REQUIRE_THROWS_AS(index->insert_many(present), std::invalid_argument);
      REQUIRE(index->size() == reference.size());
      for (int query = 0; query < 50; ++query) {
        require_same_queries(*index, reference, counter, source.query(), layout == Layout::grid ? 1.5 : 40);
      }
    }
  }
}

TEST_CASE("the logarithmic method stays exact through many levels and rebuilds", "[nearest]") {
  LookupCounter counter;
  LogarithmicNearest index(counter);
  Reference reference;
  PointSource source(Layout::uniform, 7);
  constexpr std::size_t count = 40000;
  for (std::size_t id = 0; id < count; ++id) {
    const Point point = source.query();
    index.insert(id, point);
    reference.insert(id, point);
    if (id % 1999 == 0) require_same_queries(index, reference, counter, source.query(), 5);
  }
  // Removing most of the points, oldest first, empties the big trees into tombstones and
  // forces rebuilds; the survivors must still be found.
  for (std::size_t id = 0; id < count - 300; ++id) {
    index.remove(id);
    reference.remove(id);
    if (id % 997 == 0) require_same_queries(index, reference, counter, source.query(), 30);
  }
  for (int query = 0; query < 200; ++query) {
    require_same_queries(index, reference, counter, source.query(), 40);
  }
}

// The grid's cell bounds are rounded sums: near 1e15, where doubles are 0.125 apart, a
// bound can sit a tenth of a cell from where the arithmetic puts it, and points on the
// eighths fall on and beside the bounds. Every answer must still be a scan's.
TEST_CASE("the bucket grid stays exact on its cell bounds, far out and through re-layouts", "[nearest]") {
  LookupCounter counter;
  BucketGridNearest index(counter);
  Reference reference;
  std::mt19937_64 random(9);
  std::uniform_int_distribution<int> eighths(0, 160);
  std::uniform_int_distribution<int> step(-3, 3);
  std::size_t id = 0;
  const auto add = [&](Point point) {
    index.insert(id, point);
    reference.insert(id, point);
    ++id;
  };
  // A 20 x 20 patch laid out in cells of about 0.6 (5 doubles wide), growing outwards.
  for (int i = 0; i < 2000; ++i) {
    const double reach = 0.2 + i / 2000.0;
    add({1e15 + 0.125 * std::floor(eighths(random) * reach), 0.125 * std::floor(eighths(random) * reach)});
  }
  // Far points land in the open outer cells.
  add({-1e300, 1e300});
  add({1e15, -1e300});
  for (int query = 0; query < 5000; ++query) {
    const Point some = reference.point(static_cast<std::size_t>(query * 7919) % id);
    const Point near{some.x + step(random) * 0.125, some.y + step(random) * 0.0625};
    require_same_queries(index, reference, counter, near, std::abs(step(random)) * 0.25);
  }
  require_same_queries(index, reference, counter, {0, 0}, 1e16);
  require_same_queries(index, reference, counter, {1e300, -1e300}, std::numeric_limits<double>::infinity());
}
