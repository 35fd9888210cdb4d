// MP-RRT's forest (Zucker, Kuffner & Branicky 2007): subtrees that obstacles cut off the
// search trees but that are still free, kept so that the search can reconnect them
// instead of growing them again. Bounded as in thesis §4.2: a piece under a minimum size
// is cheaper to regrow than to keep checking, and a full forest drops its oldest tree.
//
// Also the two moves between the forest and the search trees that RrtTree lacks: copying
// a subtree out into a tree of its own, and grafting one onto another tree.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "geometry/nearest/nearest_neighbors.h"
#include "planners/core/rrt_tree.h"

namespace replan::planners {

// A tree of its own holding `node` and its descendants, rooted at `node`'s point, keeping
// subtree extents if `source` does.
RrtTree copy_subtree(const RrtTree& source, std::size_t node, geometry::NearestNeighborsKind kind,
                     geometry::LookupCounter& lookups);

struct GraftedNode {
  std::size_t source;
  std::size_t target;
};

// Copies the descendants of `source_node` into `target` below `attach`, a node of `target`
// standing for `source_node` (at its point), with their edges. Returns the subtree's nodes
// with their ids in `target`, parents before children, `source_node` first (as `attach`).
std::vector<GraftedNode> graft_subtree(RrtTree& target, std::size_t attach, const RrtTree& source,
                                       std::size_t source_node);

class Forest {
 public:
  Forest(std::size_t capacity, std::size_t min_tree_size, geometry::LookupCounter& lookups);

  // Keeps a copy of `node`'s subtree of `tree` if it is large enough.
  void save(const RrtTree& tree, std::size_t node);
  // Keeps `tree` if it has at least min_tree_size() nodes, in place of the oldest tree
  // when the forest is full.
  void add(RrtTree tree);
  // Removes tree `index` (oldest first) and returns it.
  RrtTree take(std::size_t index);
  // Removes every tree and returns them, oldest first.
  std::vector<RrtTree> take_all();

  std::size_t size() const { return trees_.size(); }
  bool empty() const { return trees_.empty(); }
  const RrtTree& tree(std::size_t index) const { return trees_[index]; }
  std::size_t capacity() const { return capacity_; }
  std::size_t min_tree_size() const { return min_tree_size_; }
  void append_edges(std::vector<geometry::Segment>& out) const;

 private:
  std::size_t capacity_;
  std::size_t min_tree_size_;
  geometry::LookupCounter* lookups_;
  std::deque<RrtTree> trees_;  // oldest first
};

}  // namespace replan::planners
