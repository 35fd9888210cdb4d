#include "planners/core/rrt_tree.h"

#include <catch2/catch.hpp>
#include <random>
#include <utility>
#include <vector>

using namespace replan::geometry;
using replan::planners::GraftedNode;
using replan::planners::RrtTree;

namespace {

// Node 0 has children 1 and 2; 1 has children 3 and 4; 2 has child 5.
RrtTree small_tree(LookupCounter& lookups) {
  RrtTree tree({0, 0}, NearestNeighborsKind::logarithmic, lookups);
  tree.add({-1, 1}, 0);
  tree.add({1, 1}, 0);
  tree.add({-2, 2}, 1);
  tree.add({0, 2}, 1);
  tree.add({2, 2}, 2);
  return tree;
}

}  // namespace

TEST_CASE("removing a subtree takes its descendants and only them", "[tree]") {
  LookupCounter lookups;
  RrtTree tree = small_tree(lookups);
  CHECK(tree.remove_subtree(1) == std::vector<std::size_t>{1, 3, 4});
  CHECK(tree.size() == 3);
  CHECK_FALSE(tree.contains(3));
  const RrtTree::Children children = tree.children(0);
  CHECK(std::vector<std::size_t>(children.begin(), children.end()) == std::vector<std::size_t>{2});
  // The removed points are gone from the index too.
  CHECK(tree.nearest({-2, 2}) == 0);
  CHECK(tree.add({5, 5}, 5) == 6);  // ids are not reused
  CHECK_THROWS_AS(tree.add({1, 1}, 3), std::invalid_argument);
}

TEST_CASE("re-rooting reverses the links on the way to the old root", "[tree]") {
  LookupCounter lookups;
  RrtTree tree = small_tree(lookups);
  tree.reroot(4);
  CHECK(tree.root() == 4);
  CHECK(tree.parent(4) == RrtTree::no_parent);
  CHECK(tree.parent(1) == 4);
  CHECK(tree.parent(0) == 1);
  CHECK(tree.parent(3) == 1);
  CHECK(tree.parent(2) == 0);
  CHECK(tree.branch(5) == std::vector<Point>{{2, 2}, {1, 1}, {0, 0}, {-1, 1}, {0, 2}});
  CHECK(tree.subtree(4).size() == 6);
  std::vector<replan::geometry::Segment> edges;
  tree.append_edges(edges);
  CHECK(edges.size() == 5);
}

TEST_CASE("children keep their order through removals and re-rooting", "[tree]") {
  LookupCounter lookups;
  RrtTree tree = small_tree(lookups);
  const auto children_of = [&tree](std::size_t node) {
    const RrtTree::Children children = tree.children(node);
    return std::vector<std::size_t>(children.begin(), children.end());
  };
  tree.add({3, 3}, 0);  // node 6, 0's last child
  tree.remove_subtree(2);
  CHECK(children_of(0) == std::vector<std::size_t>{1, 6});
  // 4 leaves 1, whose remaining child is 3; 1 then takes its old parent 0 as last child.
  tree.reroot(4);
  CHECK(children_of(4) == std::vector<std::size_t>{1});
  CHECK(children_of(1) == std::vector<std::size_t>{3, 0});
  CHECK(children_of(0) == std::vector<std::size_t>{6});
  CHECK(children_of(3).empty());
  CHECK(tree.subtree(4) == std::vector<std::size_t>{4, 1, 3, 0, 6});
}

TEST_CASE("compaction renumbers the live nodes in order and keeps their links", "[tree]") {
  LookupCounter lookups;
  RrtTree tree = small_tree(lookups);
  tree.add({1, 1}, 5);  // node 6, at node 2's point: a tie that node 2 wins
  tree.remove_subtree(1);
  CHECK(tree.removed_count() == 3);
  // Live 0, 2, 5, 6 become 0, 1, 2, 3.
  const std::size_t gone = RrtTree::no_parent;
  CHECK(tree.compact() == std::vector<std::size_t>{0, gone, 1, gone, gone, 2, 3});
  CHECK(tree.id_bound() == 4);
  CHECK(tree.removed_count() == 0);
  CHECK(tree.root() == 0);
  CHECK(tree.point(1) == Point{1, 1});
  CHECK(tree.point(2) == Point{2, 2});
  CHECK(tree.parent(1) == 0);
  CHECK(tree.parent(2) == 1);
  CHECK(tree.parent(3) == 2);
  CHECK(tree.subtree(0) == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK(tree.nearest({1, 1.1}) == 1);
  CHECK(tree.nearest({-2, 2}) == 0);
  CHECK(tree.within({1.5, 1.5}, 1) == std::vector<std::size_t>{1, 2, 3});
  CHECK(tree.add({3, 0}, 1) == 4);
  CHECK(tree.nearest({3, -1}) == 4);
  tree.remove_subtree(2);
  CHECK(tree.nearest({2, 2}) == 1);
  tree.reroot(4);
  CHECK(tree.compact() == std::vector<std::size_t>{0, 1, gone, gone, 2});
  CHECK(tree.root() == 2);
  CHECK(tree.branch(0) == std::vector<Point>{{0, 0}, {1, 1}, {3, 0}});
}

// The index learns of nodes at the next query, in bulk; its answers must be those of a
// scan over the live nodes (ties to the smallest id) whatever was added, removed or
// re-rooted in between. Points on a small grid make ties common.
TEST_CASE("a tree's queries match a scan of its live nodes through bulk growth and cuts", "[tree]") {
  for (const auto kind : {NearestNeighborsKind::logarithmic, NearestNeighborsKind::brute_force,
                          NearestNeighborsKind::bucket_grid, NearestNeighborsKind::kd_tree}) {
    INFO("index " << to_string(kind));
    std::mt19937_64 random(5);
    std::uniform_int_distribution<int> coordinate(0, 60);
    const auto some_point = [&] { return Point{coordinate(random) * 0.5, coordinate(random) * 0.5}; };
    LookupCounter lookups;
    RrtTree tree({0, 0}, kind, lookups);
    const auto live_nodes = [&tree] {
      std::vector<std::size_t> live;
      for (std::size_t node = 0; node < tree.id_bound(); ++node) {
        if (tree.contains(node)) live.push_back(node);
      }
      return live;
    };
    for (int round = 0; round < 60; ++round) {
      std::vector<std::size_t> live = live_nodes();
      // Bursts of every size around the logarithmic method's buffer of 64.
      const int burst = round % 4 == 0 ? 300 : round % 3 == 0 ? 64 : round % 2 == 0 ? 63 : 1;
      for (int i = 0; i < burst; ++i) {
        live.push_back(tree.add(some_point(), live[random() % live.size()]));
      }
      if (round % 5 == 4) {
        const std::size_t cut = live[random() % live.size()];
        if (cut != tree.root()) tree.remove_subtree(cut);
      }
      if (round % 7 == 6) tree.reroot(live_nodes()[random() % tree.size()]);
      // Renumbering keeps the nodes' order, so the scan's ties still go to the same nodes.
      if (round % 3 == 1) {
        const std::vector<std::size_t> before = live_nodes();
        std::vector<Point> points;
        for (const std::size_t node : before) points.push_back(tree.point(node));
        const std::vector<std::size_t> renumbered = tree.compact();
        for (std::size_t i = 0; i < before.size(); ++i) {
          REQUIRE(renumbered[before[i]] == i);
          REQUIRE(tree.point(i) == points[i]);
        }
        REQUIRE(tree.id_bound() == before.size());
      }
      live = live_nodes();
      for (int query = 0; query < 20; ++query) {
        const Point at = some_point();
        std::size_t nearest = live.front();
        std::vector<std::size_t> within;
        const auto squared_distance = [&](std::size_t node) {
          const double dx = tree.point(node).x - at.x;
          const double dy = tree.point(node).y - at.y;
          return dx * dx + dy * dy;
        };
        for (const std::size_t node : live) {
          const double d = squared_distance(node);
          if (d < squared_distance(nearest)) nearest = node;  // ascending ids: strict < keeps the smallest
          if (d <= 2.0 * 2.0) within.push_back(node);
        }
        REQUIRE(tree.nearest(at) == nearest);
        REQUIRE(tree.within(at, 2.0) == within);
      }
    }
  }
}

// Each node's box must hold every edge below it and its own, checked from scratch after
// each kind of change: single and bulk growth (the boxes learn of new nodes in bulk),
// cuts, re-rooting and compaction.
TEST_CASE("subtree extents hold every edge of their subtrees through growth, cuts and re-rooting", "[tree]") {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(-100, 100);
  LookupCounter lookups;
  RrtTree tree({0, 0}, NearestNeighborsKind::brute_force, lookups, replan::planners::SubtreeExtents::kept);
  const auto live_nodes = [&tree] {
    std::vector<std::size_t> live;
    for (std::size_t node = 0; node < tree.id_bound(); ++node) {
      if (tree.contains(node)) live.push_back(node);
    }
    return live;
  };
  const auto holds = [](const Box& box, Point p) {
    return box.min.x <= p.x && p.x <= box.max.x && box.min.y <= p.y && p.y <= box.max.y;
  };
  std::size_t checked_edges = 0;
  for (int round = 0; round < 80; ++round) {
    std::vector<std::size_t> live = live_nodes();
    // A burst grows from one node, as a graft does; single nodes land anywhere.
    const std::size_t burst_at = live[random() % live.size()];
    const int burst = round % 3 == 0 ? 40 : 1;
    for (int i = 0; i < burst; ++i) {
      const std::size_t parent = i == 0 ? burst_at : live[live.size() - 1 - random() % std::min<std::size_t>(i, 5)];
      live.push_back(tree.add({coordinate(random), coordinate(random)}, round % 3 == 0 ? parent : burst_at));
    }
    if (round % 5 == 4) {
      const std::size_t cut = live[random() % live.size()];
      if (cut != tree.root()) tree.remove_subtree(cut);
    }
    // At times at the newest node: the path it reverses then runs through nodes whose
    // boxes the tree has not learnt of yet.
    if (round % 4 == 2) tree.reroot(live_nodes()[random() % tree.size()]);
    if (round % 4 == 0 && tree.contains(live.back())) tree.reroot(live.back());
    if (round % 9 == 8) tree.compact();
    for (const std::size_t node : live_nodes()) {
      const Box& box = tree.subtree_extent(node);
      if (node != tree.root()) REQUIRE(holds(box, tree.point(tree.parent(node))));
      for (const std::size_t below : tree.subtree(node)) {
        REQUIRE(holds(box, tree.point(below)));
        ++checked_edges;
      }
    }
  }
  CHECK(checked_edges > 10000);
}

// A restarted tree must behave as a new one, down to the work its index does, whatever
// it held before: the same answers and the same points visited for the same requests.
// With the same kind of index the old one is emptied and reused, so each kind's emptied
// index must work as a new one; with another kind the index is replaced.
TEST_CASE("a restarted tree answers and works as a new one", "[tree]") {
  const std::vector<std::pair<NearestNeighborsKind, NearestNeighborsKind>> restarts{
      {NearestNeighborsKind::bucket_grid, NearestNeighborsKind::logarithmic},
      {NearestNeighborsKind::logarithmic, NearestNeighborsKind::logarithmic},
      {NearestNeighborsKind::brute_force, NearestNeighborsKind::brute_force},
      {NearestNeighborsKind::bucket_grid, NearestNeighborsKind::bucket_grid},
      {NearestNeighborsKind::kd_tree, NearestNeighborsKind::kd_tree}};
  for (const auto& [before, after] : restarts) {
    INFO("from " << to_string(before) << " to " << to_string(after));
    LookupCounter used_lookups;
    RrtTree used({5, 5}, before, used_lookups);
    for (int i = 1; i < 500; ++i) used.add({i * 0.37, i * 0.11}, static_cast<std::size_t>(i - 1));
    CHECK(used.nearest({3, 3}) < 250);
    // Removed after indexing, so a logarithmic index is left with tombstones in its trees.
    used.remove_subtree(250);
    CHECK(used.nearest({100, 100}) == 249);
    used.restart({0, 0}, after, replan::planners::SubtreeExtents::kept);
    LookupCounter new_lookups;
    RrtTree fresh({0, 0}, after, new_lookups, replan::planners::SubtreeExtents::kept);
    const std::uint64_t visited_before = used_lookups.points_visited;
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> coordinate(-50, 50);
    for (int i = 0; i < 400; ++i) {
      const Point at{coordinate(random), coordinate(random)};
      const std::size_t near = fresh.nearest(at);
      REQUIRE(used.nearest(at) == near);
      REQUIRE(used.add(at, near) == fresh.add(at, near));
      if (i % 50 == 49) {
        fresh.remove_subtree(fresh.id_bound() - 10);
        used.remove_subtree(used.id_bound() - 10);
      }
    }
    CHECK(used.size() == fresh.size());
    CHECK(used.subtree_extent(used.root()) == fresh.subtree_extent(fresh.root()));
    CHECK(used_lookups.points_visited - visited_before == new_lookups.points_visited);
  }
}

namespace {

// Grafting as add() one node at a time does it, breadth first, children in order.
std::vector<GraftedNode> graft_node_by_node(RrtTree& target, std::size_t attach, const RrtTree& source,
                                            std::size_t source_node) {
  std::vector<GraftedNode> grafted{{source_node, attach}};
  for (std::size_t next = 0; next < grafted.size(); ++next) {
    for (const std::size_t child : source.children(grafted[next].source)) {
      grafted.push_back({child, target.add(source.point(child), grafted[next].target)});
    }
  }
  return grafted;
}

}  // namespace

// A bulk graft must leave the tree exactly as adding the nodes one by one would: the same
// nodes, parents, children in order, boxes, and index answers and work (which depend on
// the keys and the order the nodes reach the index). Sources are cut, re-rooted and
// compacted so that their ids have gaps and their children come out of id order.
TEST_CASE("grafting a subtree in bulk matches grafting it node by node", "[tree]") {
  using replan::planners::SubtreeExtents;
  for (const auto kind : {NearestNeighborsKind::logarithmic, NearestNeighborsKind::brute_force,
                          NearestNeighborsKind::bucket_grid, NearestNeighborsKind::kd_tree}) {
    for (const auto extents : {SubtreeExtents::kept, SubtreeExtents::not_kept}) {
      INFO("index " << to_string(kind) << (extents == SubtreeExtents::kept ? ", boxes kept" : ""));
      std::mt19937_64 random(17);
      std::uniform_int_distribution<int> coordinate(0, 40);
      const auto some_point = [&] { return Point{coordinate(random) * 0.5, coordinate(random) * 0.5}; };
      const auto some_node = [&random](const RrtTree& tree) {
        for (;;) {
          const std::size_t node = random() % tree.id_bound();
          if (tree.contains(node)) return node;
        }
      };
      LookupCounter bulk_lookups;
      LookupCounter single_lookups;
      LookupCounter source_lookups;
      RrtTree bulk({0, 0}, kind, bulk_lookups, extents);
      RrtTree single({0, 0}, kind, single_lookups, extents);
      std::size_t grafted_nodes = 0;
      for (int round = 0; round < 40; ++round) {
        RrtTree source(some_point(), NearestNeighborsKind::brute_force, source_lookups, extents);
        const int source_size = round % 4 == 0 ? 300 : 1 + static_cast<int>(random() % 70);
        for (int i = 1; i < source_size; ++i) source.add(some_point(), some_node(source));
        if (round % 2 == 0 && source.size() > 3) {
          const std::size_t cut = some_node(source);
          if (cut != source.root()) source.remove_subtree(cut);
        }
        if (round % 3 == 0) source.reroot(some_node(source));
        if (round % 5 == 0) source.compact();
        const std::size_t from = round % 2 == 0 ? source.root() : some_node(source);
        // Both trees hold the same nodes under the same ids, so one pick serves both.
        const std::size_t attach = some_node(bulk);
        const std::vector<GraftedNode> expected = graft_node_by_node(single, attach, source, from);
        const std::vector<GraftedNode> grafted = bulk.graft(attach, source, from);
        REQUIRE(grafted.size() == expected.size());
        for (std::size_t i = 0; i < grafted.size(); ++i) {
          REQUIRE(grafted[i].source == expected[i].source);
          REQUIRE(grafted[i].target == expected[i].target);
        }
        grafted_nodes += grafted.size() - 1;
        if (round % 6 == 5) {
          const std::size_t cut = some_node(bulk);
          if (cut != bulk.root()) {
            REQUIRE(bulk.remove_subtree(cut) == single.remove_subtree(cut));
          }
        }
        if (round % 7 == 6) {
          const std::size_t new_root = some_node(bulk);
          bulk.reroot(new_root);
          single.reroot(new_root);
        }
        if (round % 8 == 7) REQUIRE(bulk.compact() == single.compact());
        REQUIRE(bulk.id_bound() == single.id_bound());
        REQUIRE(bulk.size() == single.size());
        REQUIRE(bulk.root() == single.root());
        for (std::size_t node = 0; node < bulk.id_bound(); ++node) {
          REQUIRE(bulk.contains(node) == single.contains(node));
          if (!bulk.contains(node)) continue;
          REQUIRE(bulk.point(node) == single.point(node));
          REQUIRE(bulk.parent(node) == single.parent(node));
          const RrtTree::Children bulk_children = bulk.children(node);
          const RrtTree::Children single_children = single.children(node);
          REQUIRE(std::vector<std::size_t>(bulk_children.begin(), bulk_children.end()) ==
                  std::vector<std::size_t>(single_children.begin(), single_children.end()));
          if (extents == SubtreeExtents::kept) REQUIRE(bulk.subtree_extent(node) == single.subtree_extent(node));
        }
        for (int query = 0; query < 10; ++query) {
          const Point at = some_point();
          REQUIRE(bulk.nearest(at) == single.nearest(at));
          REQUIRE(bulk.within(at, 1.5) == single.within(at, 1.5));
        }
        REQUIRE(bulk_lookups.points_visited == single_lookups.points_visited);
      }
      CHECK(grafted_nodes > 1000);
    }
  }
}

TEST_CASE("grafting refuses nodes outside its trees and a tree grafting from itself", "[tree]") {
  LookupCounter lookups;
  RrtTree tree = small_tree(lookups);
  RrtTree other = small_tree(lookups);
  other.remove_subtree(2);
  CHECK_THROWS_AS(tree.graft(0, tree, 1), std::invalid_argument);
  CHECK_THROWS_AS(tree.graft(0, other, 2), std::invalid_argument);
  CHECK_THROWS_AS(other.graft(5, tree, 1), std::invalid_argument);
  CHECK(tree.size() == 6);
  CHECK(other.size() == 4);
}
