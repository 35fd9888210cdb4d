#include "planners/mprrt/forest.h"

#include <iterator>

namespace replan::planners {

RrtTree copy_subtree(const RrtTree& source, std::size_t node, geometry::NearestNeighborsKind kind,
                     geometry::LookupCounter& lookups) {
  RrtTree copy(source.point(node), kind, lookups, source.subtree_extents());
  graft_subtree(copy, copy.root(), source, node);
  return copy;
}

std::vector<GraftedNode> graft_subtree(RrtTree& target, std::size_t attach, const RrtTree& source,
                                       std::size_t source_node) {
  // Breadth first, the list itself the queue: each parent is copied before its children.
  std::vector<GraftedNode> grafted{{source_node, attach}};
  if (source_node == source.root()) {
    grafted.reserve(source.size());
    target.reserve(source.size() - 1);
  }
  for (std::size_t next = 0; next < grafted.size(); ++next) {
    const GraftedNode parent = grafted[next];
    for (const std::size_t child : source.children(parent.source)) {
      grafted.push_back({child, target.add(source.point(child), parent.target)});
    }
  }
  return grafted;
}

Forest::Forest(std::size_t capacity, std::size_t min_tree_size, geometry::LookupCounter& lookups)
    : capacity_(capacity), min_tree_size_(min_tree_size), lookups_(&lookups) {}

void Forest::save(const RrtTree& tree, std::size_t node) {
  // Counting first spares copying the many small pieces that would be dropped. The
  // forest's trees are never searched, so the index cheapest to fill holds them.
  if (tree.subtree(node).size() >= min_tree_size_) {
    add(copy_subtree(tree, node, geometry::NearestNeighborsKind::brute_force, *lookups_));
  }
}

void Forest::add(RrtTree tree) {
  if (capacity_ == 0 || tree.size() < min_tree_size_) return;
  if (trees_.size() == capacity_) trees_.pop_front();
  trees_.push_back(std::move(tree));
}

RrtTree Forest::take(std::size_t index) {
  const auto position = trees_.begin() + static_cast<std::ptrdiff_t>(index);
  RrtTree taken = std::move(*position);
  trees_.erase(position);
  return taken;
}

std::vector<RrtTree> Forest::take_all() {
  std::vector<RrtTree> taken(std::make_move_iterator(trees_.begin()), std::make_move_iterator(trees_.end()));
  trees_.clear();
  return taken;
}

void Forest::append_edges(std::vector<geometry::Segment>& out) const {
  for (const RrtTree& tree : trees_) tree.append_edges(out);
}

}  // namespace replan::planners
