// MP-RRT's forest (Zucker, Kuffner & Branicky 2007): subtrees that obstacles cut off the
// search trees but that are still free, kept so that the search can reconnect them
// instead of growing them again. Bounded as in thesis §4.2: a piece under a minimum size
// is cheaper to regrow than to keep checking, and a full forest drops its oldest tree.
//
// As the forest and the search trees keep cutting trees into new ones and dropping them,
// the forest keeps a few dropped trees for their storage.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "geometry/nearest/nearest_neighbors.h"
#include "planners/core/rrt_tree.h"

namespace replan::planners {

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
  // A tree with just a root, built in a recycled tree's storage if one is kept.
  RrtTree new_tree(geometry::Point root, geometry::NearestNeighborsKind kind, SubtreeExtents extents);
  // Keeps a tree no longer needed for its storage, if fewer than max_spare_trees are kept.
  void recycle(RrtTree tree);
  // A tick makes a goal piece and a few forest pieces; more spares would only hold memory.
  static constexpr std::size_t max_spare_trees = 4;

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
  std::vector<RrtTree> spare_trees_;
};

}  // namespace replan::planners
