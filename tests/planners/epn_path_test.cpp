#include "planners/epn/epn_path.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "geometry/base/random.h"
#include "geometry/exact/box_ops.h"
#include "geometry/exact/segment_box.h"

using namespace replan::geometry;
using namespace replan::planners;

namespace {

constexpr double pi = 3.14159265358979323846;

EpnWeights length_only() {
  EpnWeights weights;
  weights.distance = 1;
  return weights;
}

// 300 x 100, a point robot; walls across the middle row: A, then B as two touching
// strips, then C.
CollisionChecker three_walls() {
  CollisionChecker known(Box{{0, 0}, {300, 100}}, 0);
  known.add_static(Obstacle{0, Box{{50, 10}, {52, 90}}});
  known.add_static(Obstacle{1, Box{{100, 10}, {101, 90}}});
  known.add_static(Obstacle{2, Box{{101, 10}, {102, 90}}});
  known.add_static(Obstacle{3, Box{{200, 10}, {202, 90}}});
  return known;
}

}  // namespace

TEST_CASE("eq. 2.1 weighs length, the sharpest turn over its shorter segment and the worst clearance", "[epn]") {
  CollisionChecker known(Box{{0, 0}, {200, 200}}, 0);
  known.add_static(Obstacle{0, Box{{113, 50}, {120, 60}}});  // 3 units right of the second segment
  EpnWeights weights;
  weights.distance = 1;
  weights.smoothness = 10;
  weights.clearance = 3;
  weights.desired_clearance = 5;
  weights.clearance_steepness = 0.2;
  EpnPath path({{10, 10}, {110, 10}, {110, 110}});
  path.evaluate(EpnEvaluator(known, weights));

  REQUIRE(path.feasible());
  CHECK(path.length() == Approx(200));
  CHECK(path.smoothness() == Approx(pi / 2 / 100));
  // The first segment is free 5 units to either side; the second only 3 to its right, so
  // g = τ/2 and c = e^{0.2 x 2.5} - 1.
  CHECK(path.node(0).clearance_penalty == 0);
  CHECK(path.node(1).clearance_penalty == Approx(std::expm1(0.5)));
  CHECK(path.clearance() == Approx(std::expm1(0.5)));
  CHECK(path.cost() == Approx(200 + 10 * pi / 200 + 3 * std::expm1(0.5)));
  // One walk per segment; probes: two at τ for the first, two at τ and two at τ/2 for the second.
  CHECK(known.collision_checks() == 3 + 5);
}

TEST_CASE("eq. 2.2 counts obstacle regions crossed, touching rectangles as one, over unfeasible segments", "[epn]") {
  const CollisionChecker known = three_walls();
  EpnPath path({{20, 50}, {150, 50}, {250, 50}, {280, 50}});
  path.evaluate(EpnEvaluator(known, length_only()));

  CHECK_FALSE(path.feasible());
  CHECK(path.node(0).crossings == 2);  // A, then B's two strips
  CHECK(path.node(1).crossings == 1);  // C
  CHECK(path.node(2).crossings == 0);
  CHECK(path.node(0).crosses_static);
  CHECK(path.intersections() == 3);                                   // μ
  CHECK(path.intersections_per_unfeasible_segment() == Approx(1.5));  // η
  CHECK(path.cost() == Approx(4.5));
  // Walks: A, B1, B2, the free rest (4); C, the rest (2); the free segment (1). Points:
  // the two with no free segment beside them (2).
  CHECK(known.collision_checks() == 9);
}

TEST_CASE("a node inside an obstacle is unfeasible, and so are both its segments", "[epn]") {
  const CollisionChecker known = three_walls();
  EpnPath path({{20, 50}, {51, 50}, {80, 50}});
  path.evaluate(EpnEvaluator(known, length_only()));
  CHECK_FALSE(path.node(1).point_free);
  CHECK(path.node(0).point_free);
  CHECK(path.node(0).crossings == 1);
  CHECK(path.node(1).crossings == 1);
  CHECK(path.cost() == Approx(2 + 1));
}

TEST_CASE("re-evaluation asks only about what an edit or a change of the world touched", "[epn]") {
  CollisionChecker known = three_walls();
  const EpnWeights weights = length_only();
  EpnPath path({{20, 95}, {120, 95}, {180, 95}, {280, 95}});
  path.evaluate(EpnEvaluator(known, weights));
  REQUIRE(path.feasible());

  known.reset_collision_checks();
  path.move_node(2, {180, 96});  // two segments change
  path.evaluate(EpnEvaluator(known, weights));
  CHECK(known.collision_checks() == 2);

  known.reset_collision_checks();
  CHECK_FALSE(path.forget_near({{Box{{130, 0}, {150, 20}}, EpnPath::Change::moved}}));
  path.evaluate(EpnEvaluator(known, weights));
  CHECK(known.collision_checks() == 0);

  known.set_moving(10, Box{{130, 93}, {140, 99}});  // now on the second segment
  CHECK(path.forget_near({{Box{{125, 88}, {145, 100}}, EpnPath::Change::moved}}));
  path.evaluate(EpnEvaluator(known, weights));
  CHECK_FALSE(path.feasible());
  CHECK(path.node(1).crossings == 1);
  CHECK_FALSE(path.node(1).crosses_static);
}

TEST_CASE("a segment through a static wall is not counted again when a moving obstacle passes", "[epn]") {
  CollisionChecker known = three_walls();
  const EpnWeights weights = length_only();
  EpnPath path({{20, 50}, {80, 50}});
  path.evaluate(EpnEvaluator(known, weights));
  known.reset_collision_checks();
  CHECK_FALSE(path.forget_near({{Box{{40, 40}, {70, 60}}, EpnPath::Change::moved}}));
  CHECK(path.forget_near({{Box{{40, 40}, {70, 60}}, EpnPath::Change::appeared}}));
  path.evaluate(EpnEvaluator(known, weights));
  CHECK(known.collision_checks() == 2);
}

// Each region of one call forgets what it would alone: here only the free segment that a
// moving obstacle's region reaches is walked again.
TEST_CASE("changes given together each forget the segments they reach", "[epn]") {
  CollisionChecker known = three_walls();
  const EpnWeights weights = length_only();
  // Through wall A, then up, then above every wall.
  EpnPath path({{20, 50}, {80, 50}, {80, 95}, {280, 95}});
  path.evaluate(EpnEvaluator(known, weights));
  REQUIRE(path.node(0).crosses_static);
  known.reset_collision_checks();
  const std::vector<EpnPath::ChangedRegion> regions{{Box{{40, 40}, {70, 60}}, EpnPath::Change::moved},
                                                    {Box{{75, 70}, {85, 80}}, EpnPath::Change::moved},
                                                    {Box{{250, 0}, {260, 20}}, EpnPath::Change::appeared}};
  CHECK(path.forget_near(regions));
  CHECK_FALSE(path.evaluated());
  path.evaluate(EpnEvaluator(known, weights));
  CHECK(known.collision_checks() == 1);  // the walk along the free segment up

  // An obstacle appearing where one moved: the segment through A is walked again (A, the rest).
  known.reset_collision_checks();
  CHECK(path.forget_near(
      {{Box{{40, 40}, {70, 60}}, EpnPath::Change::moved}, {Box{{30, 45}, {35, 55}}, EpnPath::Change::appeared}}));
  path.evaluate(EpnEvaluator(known, weights));
  CHECK(known.collision_checks() == 2);

  // Nothing near: nothing forgotten.
  CHECK_FALSE(path.forget_near({{Box{{150, 20}, {160, 30}}, EpnPath::Change::moved}}));
  CHECK(path.evaluated());
}

TEST_CASE("with a memo, a segment several paths share is asked about once", "[epn]") {
  const CollisionChecker known = three_walls();
  EpnSegmentMemo memo;
  const EpnEvaluator evaluator(known, length_only(), &memo);
  EpnPath first({{20, 95}, {120, 95}, {280, 95}});
  EpnPath second({{20, 95}, {120, 95}, {280, 97}});
  first.evaluate(evaluator);
  const auto after_first = known.collision_checks();
  second.evaluate(evaluator);
  CHECK(known.collision_checks() - after_first == 1);  // only the segment they do not share
}

TEST_CASE("any feasible path is better than any unfeasible one", "[epn]") {
  const CollisionChecker known = three_walls();
  EpnPath long_feasible({{20, 95}, {150, 98}, {280, 95}});
  EpnPath short_unfeasible({{20, 50}, {80, 50}});
  EpnPath shorter_feasible({{20, 95}, {280, 95}});
  for (EpnPath* path : {&long_feasible, &short_unfeasible, &shorter_feasible}) {
    path->evaluate(EpnEvaluator(known, length_only()));
  }
  CHECK(is_better(long_feasible, short_unfeasible));
  CHECK_FALSE(is_better(short_unfeasible, long_feasible));
  CHECK(is_better(shorter_feasible, long_feasible));
}

TEST_CASE("a copy with room keeps the nodes, their states and the evaluation", "[epn]") {
  CollisionChecker known = three_walls();
  EpnPath path({{20, 50}, {80, 50}, {80, 95}, {280, 95}});
  path.evaluate(EpnEvaluator(known, length_only()));
  EpnPath copy = path.copy_with_room(3);
  CHECK(copy.points() == path.points());
  CHECK(copy.evaluated());
  CHECK(copy.feasible() == path.feasible());
  CHECK(copy.cost() == path.cost());
  CHECK(copy.node(0).crossings == 1);  // wall A
  // Its states are the original's: inserting a node re-evaluates only its two segments.
  copy.insert_node(3, {180, 95});
  known.reset_collision_checks();
  copy.evaluate(EpnEvaluator(known, length_only()));
  CHECK(known.collision_checks() == 2);
  CHECK(copy.cost() == path.cost());
}

// From scratch: every corner of the path with repeated nodes merged, its turn over its
// shorter segment. Random nodes on a coarse lattice give repeats, straight runs and turns
// back.
TEST_CASE("smooth(p) is the sharpest turn over its shorter segment at every corner", "[epn]") {
  const CollisionChecker known(Box{{0, 0}, {100, 100}}, 0);
  replan::Random random(11);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Point> points;
    const int nodes = 2 + static_cast<int>(random.below(10));
    for (int i = 0; i < nodes; ++i) {
      const double spacing = random.chance(0.5) ? 10 : 0.5;
      points.push_back(
          {5 + spacing * static_cast<double>(random.below(8)), 5 + spacing * static_cast<double>(random.below(8))});
    }
    EpnPath path(points);
    path.evaluate(EpnEvaluator(known, length_only()));
    std::vector<Point> corners;
    for (const Point p : points) {
      if (corners.empty() || corners.back() != p) corners.push_back(p);
    }
    double sharpest = 0;
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
      const double shorter = std::min(distance(corners[i - 1], corners[i]), distance(corners[i], corners[i + 1]));
      sharpest = std::max(sharpest, turn_angle(corners[i - 1], corners[i], corners[i + 1]) / shorter);
    }
    INFO("trial " << trial);
    CHECK(path.smoothness() == sharpest);
  }
}

// Against a std::map filled alongside: enough segments to make the table grow several
// times, many asked again, and a world change that must forget them all.
TEST_CASE("the segment memo answers as a map of the segments given in this world", "[epn]") {
  EpnSegmentMemo memo;
  replan::Random random(5);
  for (int world = 0; world < 3; ++world) {
    std::map<std::array<double, 4>, std::size_t> truth;
    for (int k = 0; k < 5000; ++k) {
      // A coarse lattice, so that many segments come again.
      const auto coordinate = [&] { return static_cast<double>(random.below(12)); };
      const Segment segment{{coordinate(), coordinate()}, {coordinate(), coordinate()}};
      const auto key = std::array{segment.source.x, segment.source.y, segment.target.x, segment.target.y};
      const auto [entry, added] = memo.find_or_add(segment);
      const auto known = truth.find(key);
      REQUIRE(added == (known == truth.end()));
      if (added) {
        entry.crossings = truth.size() + 1;
        truth[key] = entry.crossings;
      } else {
        REQUIRE(entry.crossings == known->second);
      }
    }
    memo.clear();
  }
  // -0 and 0 are one coordinate.
  memo.find_or_add(Segment{{0, 1}, {2, 3}}).first.crossings = 7;
  const auto [entry, added] = memo.find_or_add(Segment{{-0.0, 1}, {2, 3}});
  CHECK_FALSE(added);
  CHECK(entry.crossings == 7);
}

// From scratch, on paths and changes on a coarse lattice, so that nodes fall on the
// regions' edges and segments touch their corners: a node is forgotten iff a region
// (closed) holds it; a segment iff a region meets it, a moving one only if the segment was
// not known to cross a static obstacle.
TEST_CASE("forget_near forgets exactly the nodes and segments the changes reach", "[epn]") {
  const CollisionChecker known = three_walls();
  replan::Random random(17);
  const auto lattice = [&](double step, int count) { return step * static_cast<double>(random.below(count)); };
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<Point> points;
    const int nodes = 2 + static_cast<int>(random.below(12));
    for (int i = 0; i < nodes; ++i) points.push_back({5 + lattice(10, 30), 5 + lattice(10, 10)});
    EpnPath path(points);
    path.evaluate(EpnEvaluator(known, length_only()));
    std::vector<EpnPath::ChangedRegion> regions;
    const int changes = static_cast<int>(random.below(6));
    for (int k = 0; k < changes; ++k) {
      const Point corner{lattice(10, 30), lattice(10, 10)};
      regions.push_back({Box{corner, {corner.x + lattice(5, 6), corner.y + lattice(5, 6)}},
                         random.chance(0.5) ? EpnPath::Change::moved : EpnPath::Change::appeared});
    }
    const EpnPath before = path;
    const bool forgot = path.forget_near(regions);
    bool expected_forgot = false;
    INFO("trial " << trial);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const bool held = std::any_of(regions.begin(), regions.end(), [&](const EpnPath::ChangedRegion& region) {
        return contains(region.box, points[i]);
      });
      CHECK(path.node(i).point_current == !held);
      expected_forgot = expected_forgot || held;
      if (i + 1 == points.size()) break;
      const Segment segment{points[i], points[i + 1]};
      const bool static_crossed = before.node(i).crosses_static;
      const bool met = std::any_of(regions.begin(), regions.end(), [&](const EpnPath::ChangedRegion& region) {
        return (region.change == EpnPath::Change::appeared || !static_crossed) && do_intersect(segment, region.box);
      });
      CHECK(path.node(i).segment_current == !met);
      expected_forgot = expected_forgot || met;
    }
    CHECK(forgot == expected_forgot);
    CHECK(path.evaluated() == !expected_forgot);
  }
}

// From scratch after every edit: dist(p) sums the segments' lengths in order, μ their
// crossings, η over the unfeasible ones, and eq. 2.2 is μ + η.
TEST_CASE("the evaluations' sums are made afresh after every edit", "[epn]") {
  const CollisionChecker known = three_walls();
  const EpnEvaluator evaluator(known, length_only());
  replan::Random random(23);
  EpnPath path({{20, 50}, {280, 50}});
  for (int edit = 0; edit < 300; ++edit) {
    const Point point{5 + static_cast<double>(random.below(290)), 5 + static_cast<double>(random.below(90))};
    if (path.size() > 2 && random.chance(0.3)) {
      path.erase_node(1 + random.below(path.size() - 2));
    } else if (path.size() > 2 && random.chance(0.5)) {
      path.move_node(1 + random.below(path.size() - 2), point);
    } else {
      path.insert_node(1 + random.below(path.size() - 1), point);
    }
    path.evaluate(evaluator);
    double length = 0;
    std::size_t crossings = 0, unfeasible = 0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      length += distance(path.point(i), path.point(i + 1));
      const std::size_t crossed = EpnEvaluator(known, length_only()).obstacle_regions(path.segment(i)).size();
      crossings += crossed;
      unfeasible += crossed > 0 ? 1 : 0;
    }
    INFO("edit " << edit);
    CHECK(path.length() == length);
    CHECK(path.intersections() == crossings);
    CHECK(path.feasible() == (crossings == 0));
    const double eta = unfeasible == 0 ? 0 : static_cast<double>(crossings) / static_cast<double>(unfeasible);
    CHECK(path.intersections_per_unfeasible_segment() == eta);
    CHECK(path.cost() == (path.feasible() ? length : static_cast<double>(crossings) + eta));
  }
}

// The same truth as above through edits of one path, which keeps the turns it measured:
// moves, insertions and deletions on a coarse lattice make and undo repeats next to the
// turns kept, and joining two paths puts kept turns beside new segments.
TEST_CASE("smooth(p) stays the sharpest turn over its shorter segment through edits", "[epn]") {
  const CollisionChecker known(Box{{0, 0}, {100, 100}}, 0);
  const EpnEvaluator evaluator(known, length_only());
  replan::Random random(29);
  const auto lattice_point = [&] {
    return Point{5 + 10 * static_cast<double>(random.below(4)), 5 + 10 * static_cast<double>(random.below(4))};
  };
  const auto from_scratch = [](const EpnPath& path) {
    std::vector<Point> corners;
    for (const Point p : path.points()) {
      if (corners.empty() || corners.back() != p) corners.push_back(p);
    }
    double sharpest = 0;
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
      const double shorter = std::min(distance(corners[i - 1], corners[i]), distance(corners[i], corners[i + 1]));
      sharpest = std::max(sharpest, turn_angle(corners[i - 1], corners[i], corners[i + 1]) / shorter);
    }
    return sharpest;
  };
  EpnPath path({lattice_point(), lattice_point(), lattice_point()});
  EpnPath other({lattice_point(), lattice_point(), lattice_point(), lattice_point()});
  other.evaluate(evaluator);
  for (int edit = 0; edit < 2000; ++edit) {
    const std::size_t choice = random.below(4);
    if (choice == 0 && path.size() > 2) {
      path.erase_node(1 + random.below(path.size() - 2));
    } else if (choice == 1) {
      path.move_node(random.below(path.size()), lattice_point());
    } else if (choice == 2 || path.size() < 4) {
      path.insert_node(1 + random.below(path.size() - 1), lattice_point());
    } else {
      path = EpnPath::joined(path, random.below(path.size() - 1), other, 1 + random.below(other.size() - 1));
    }
    if (path.size() > 12) path = EpnPath({path.point(0), path.point(path.size() - 1)});
    path.evaluate(evaluator);
    INFO("edit " << edit);
    REQUIRE(path.smoothness() == from_scratch(path));
  }
}
