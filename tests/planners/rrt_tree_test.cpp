#include "planners/core/rrt_tree.h"

#include <catch2/catch.hpp>

using namespace replan::geometry;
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
  CHECK(tree.children(0) == std::vector<std::size_t>{2});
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
