#include "planners/drrt/drrt_invalidation.h"

#include <catch2/catch.hpp>
#include <set>

#include "geometry/base/random.h"
#include "support/exact_oracle.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;
using namespace replan::testing;

namespace {

constexpr double side = 200;
constexpr double half_size = 2.5;
const Box bounds{{0, 0}, {side, side}};

// Quarter units: inflation by 2.5 stays exact and segments often touch box edges and corners.
double quarter_units(Random& random, double low, double high) {
  return low + static_cast<double>(random.below(static_cast<std::uint64_t>((high - low) * 4))) / 4;
}

Point random_point(Random& random) {
  return {quarter_units(random, half_size + 1, side - half_size - 1),
          quarter_units(random, half_size + 1, side - half_size - 1)};
}

Box random_box(Random& random) {
  const Point corner{quarter_units(random, 0, side - 10), quarter_units(random, 0, side - 10)};
  return {corner, {corner.x + quarter_units(random, 0, 30), corner.y + quarter_units(random, 0, 30)}};
}

// Random parents give long, crossing edges: many cells per edge, many boxes per cell.
RrtTree random_tree(Random& random, LookupCounter& lookups) {
  RrtTree tree(random_point(random), NearestNeighborsKind::brute_force, lookups);
  for (int i = 0; i < 80; ++i) tree.add(random_point(random), random.below(tree.id_bound()));
  return tree;
}

// Half the boxes appear, half are moving obstacles that moved here from elsewhere.
WorldChanges random_changes(Random& random, CollisionChecker& known, ObstacleId& next_id) {
  WorldChanges changes;
  const std::uint64_t count = 1 + random.below(4);
  for (std::uint64_t i = 0; i < count; ++i) {
    const Box box = random_box(random);
    if (random.chance(0.5)) {
      const Obstacle obstacle{next_id++, box, replan::geometry::ObstacleKind::hidden};
      known.add_static(obstacle);
      changes.appeared.push_back(obstacle);
    } else {
      const ObstacleId id = next_id++;
      known.set_moving(id, box);
      changes.moved.push_back(MovedObstacle{id, Box{{0, 0}, {1, 1}}, box});
    }
  }
  return changes;
}

// The brute-force answer in rationals: every node whose edge meets a new box, or one of
// whose ancestors' edges does.
std::set<std::size_t> expected_removals(const RrtTree& tree, const WorldChanges& changes) {
  std::vector<ExactBox> boxes;
  for (const Obstacle& obstacle : changes.appeared) boxes.push_back(exact_inflate(obstacle.box, half_size));
  for (const MovedObstacle& moved : changes.moved) boxes.push_back(exact_inflate(moved.after, half_size));
  const auto cut = [&](std::size_t node) {
    const Segment edge{tree.point(tree.parent(node)), tree.point(node)};
    for (const ExactBox& box : boxes) {
      if (exact_entry(edge, box)) return true;
    }
    return false;
  };
  std::set<std::size_t> removed;
  for (std::size_t node = 0; node < tree.id_bound(); ++node) {
    if (!tree.contains(node)) continue;
    for (std::size_t up = node; tree.parent(up) != RrtTree::no_parent; up = tree.parent(up)) {
      if (cut(up)) {
        removed.insert(node);
        break;
      }
    }
  }
  return removed;
}

std::multiset<std::pair<double, double>> points_of(const RrtTree& tree, const std::set<std::size_t>& nodes) {
  std::multiset<std::pair<double, double>> points;
  for (const std::size_t node : nodes) points.insert({tree.point(node).x, tree.point(node).y});
  return points;
}

std::size_t edges_meeting_boxes(const RrtTree& tree, const std::vector<Box>& boxes) {
  std::size_t count = 0;
  for (std::size_t node = 0; node < tree.id_bound(); ++node) {
    if (!tree.contains(node) || tree.parent(node) == RrtTree::no_parent) continue;
    const Box extent = replan::geometry::bounding_box({tree.point(tree.parent(node)), tree.point(node)});
    for (const Box& box : boxes) {
      if (replan::geometry::overlaps(extent, box)) {
        ++count;
        break;
      }
    }
  }
  return count;
}

// Trims the tree for the changes and compares with the brute-force answer.
void check_trim(RrtTree& tree, BranchTrimmer& trimmer, const WorldChanges& changes, const CollisionChecker& known) {
  const std::set<std::size_t> expected = expected_removals(tree, changes);
  std::set<std::size_t> survivors;
  for (std::size_t node = 0; node < tree.id_bound(); ++node) {
    if (tree.contains(node) && !expected.count(node)) survivors.insert(node);
  }
  const auto expected_points = points_of(tree, expected);
  const std::vector<Box> boxes = changed_obstacle_boxes(changes, half_size);
  const std::size_t near_edges = edges_meeting_boxes(tree, boxes);
  const std::uint64_t checks_before = known.collision_checks();

  const std::vector<Point> removed = trimmer.trim(tree, boxes, known);

  std::set<std::size_t> alive;
  for (std::size_t node = 0; node < tree.id_bound(); ++node) {
    if (tree.contains(node)) alive.insert(node);
  }
  CHECK(alive == survivors);
  std::multiset<std::pair<double, double>> removed_points;
  for (const Point& point : removed) removed_points.insert({point.x, point.y});
  CHECK(removed_points == expected_points);
  // Only edges near the changed boxes were checked, each at most once.
  CHECK(known.collision_checks() - checks_before <= near_edges);
}

// Re-roots at a random live node, telling the trimmer as the planner does.
void reroot_at_random(Random& random, RrtTree& tree, BranchTrimmer& trimmer) {
  std::size_t new_root = random.below(tree.id_bound());
  while (!tree.contains(new_root)) new_root = random.below(tree.id_bound());
  std::vector<std::size_t> chain;
  for (std::size_t node = new_root; node != RrtTree::no_parent; node = tree.parent(node)) chain.push_back(node);
  tree.reroot(new_root);
  for (const std::size_t node : chain) {
    if (tree.parent(node) != RrtTree::no_parent) trimmer.refile_edge(tree, node);
  }
}

// Up to `tries` random nodes, each kept only if its edge is free, as a planner's are.
void add_free_nodes(Random& random, RrtTree& tree, const CollisionChecker& known, int tries) {
  for (int i = 0; i < tries; ++i) {
    std::size_t parent = random.below(tree.id_bound());
    while (!tree.contains(parent)) parent = random.below(tree.id_bound());
    const Point point = random_point(random);
    if (known.is_free(Segment{tree.point(parent), point})) tree.add(point, parent);
  }
}

}  // namespace

TEST_CASE(
    "trimming removes exactly the nodes whose edge a new obstacle cuts, and their descendants, also after re-rooting "
    "and compaction",
    "[drrt]") {
  Random random(0xd2);
  std::size_t removed_in_all = 0;
  std::size_t compacted = 0;  // trials whose compaction renumbered nodes
  for (int trial = 0; trial < 200; ++trial) {
    INFO("trial " << trial);
    CollisionChecker known(bounds, half_size);
    LookupCounter lookups;
    RrtTree tree = random_tree(random, lookups);
    // Small cells, so edges and boxes span many of them.
    BranchTrimmer trimmer(bounds, 8);
    trimmer.file_new_edges(tree);
    ObstacleId next_id = 0;
    const std::size_t before = tree.size();
    check_trim(tree, trimmer, random_changes(random, known, next_id), known);
    removed_in_all += before - tree.size();

    // Re-rooting hands edges to their other ends; the trimmer is told as the planner tells it.
    reroot_at_random(random, tree, trimmer);
    add_free_nodes(random, tree, known, 20);
    trimmer.file_new_edges(tree);
    check_trim(tree, trimmer, random_changes(random, known, next_id), known);

    // Compaction renumbers the nodes; renumbered too, the trimmer still names their edges,
    // those added but not filed yet included.
    add_free_nodes(random, tree, known, 20);
    if (tree.removed_count() > 0) ++compacted;
    trimmer.renumber(tree, tree.compact());
    trimmer.file_new_edges(tree);
    reroot_at_random(random, tree, trimmer);
    check_trim(tree, trimmer, random_changes(random, known, next_id), known);
  }
  // The trials do cut trees, not only leave them whole.
  CHECK(removed_in_all > 1000);
  CHECK(compacted > 100);
}

TEST_CASE("a cleared trimmer trims a restarted tree as a new one would", "[drrt]") {
  Random random(0xc1);
  LookupCounter lookups;
  RrtTree tree = random_tree(random, lookups);
  BranchTrimmer trimmer(bounds, 8);
  trimmer.file_new_edges(tree);
  for (int trial = 0; trial < 100; ++trial) {
    INFO("trial " << trial);
    // A world of its own for each tree: a planner's trees see changes only after they grew.
    CollisionChecker old_world(bounds, half_size);
    ObstacleId next_id = 0;
    trimmer.trim(tree, changed_obstacle_boxes(random_changes(random, old_world, next_id), half_size), old_world);
    // The old tree's entries name ids the new tree gives again.
    tree.restart(random_point(random), NearestNeighborsKind::brute_force, SubtreeExtents::not_kept);
    trimmer.clear();
    for (int i = 0; i < 80; ++i) tree.add(random_point(random), random.below(tree.id_bound()));
    trimmer.file_new_edges(tree);
    CollisionChecker known(bounds, half_size);
    check_trim(tree, trimmer, random_changes(random, known, next_id), known);
  }
}

TEST_CASE("a moving obstacle's old place cuts nothing; its new place does", "[drrt]") {
  WorldChanges changes;
  changes.moved.push_back(MovedObstacle{7, Box{{10, 10}, {20, 20}}, Box{{12, 10}, {22, 20}}});
  changes.appeared.push_back(Obstacle{3, Box{{50, 50}, {60, 70}}, replan::geometry::ObstacleKind::hidden});
  CHECK(changed_obstacle_boxes(changes, 5) == std::vector<Box>{{{45, 45}, {65, 75}}, {{7, 5}, {27, 25}}});
}
