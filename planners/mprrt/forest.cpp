#include "planners/mprrt/forest.h"

#include <iterator>

namespace replan::planners {

Forest::Forest(std::size_t capacity, std::size_t min_tree_size, geometry::LookupCounter& lookups)
    : capacity_(capacity), min_tree_size_(min_tree_size), lookups_(&lookups) {}

namespace {

// Counts no further than it must: most pieces worth keeping are far larger.
bool has_at_least(const RrtTree& tree, std::size_t node, std::size_t count) {
  std::vector<std::size_t> to_visit{node};
  std::size_t seen = 0;
  while (!to_visit.empty() && seen < count) {
    const std::size_t next = to_visit.back();
    to_visit.pop_back();
    ++seen;
    for (const std::size_t child : tree.children(next)) to_visit.push_back(child);
  }
  return seen >= count;
}

}  // namespace

void Forest::save(const RrtTree& tree, std::size_t node) {
  // Counting first spares copying the many small pieces that would be dropped. The
  // forest's trees are never searched, so the index cheapest to fill holds them.
  if (capacity_ > 0 && has_at_least(tree, node, min_tree_size_)) {
    RrtTree copy = new_tree(tree.point(node), geometry::NearestNeighborsKind::brute_force, tree.subtree_extents());
    copy.graft(copy.root(), tree, node);
    add(std::move(copy));
  }
}

void Forest::add(RrtTree tree) {
  if (capacity_ == 0 || tree.size() < min_tree_size_) {
    recycle(std::move(tree));
    return;
  }
  if (trees_.size() == capacity_) {
    recycle(std::move(trees_.front()));
    trees_.pop_front();
  }
  trees_.push_back(std::move(tree));
}

RrtTree Forest::new_tree(geometry::Point root, geometry::NearestNeighborsKind kind, SubtreeExtents extents) {
  if (spare_trees_.empty()) return RrtTree(root, kind, *lookups_, extents);
  RrtTree tree = std::move(spare_trees_.back());
  spare_trees_.pop_back();
  tree.restart(root, kind, extents);
  return tree;
}

void Forest::recycle(RrtTree tree) {
  if (spare_trees_.size() < max_spare_trees) spare_trees_.push_back(std::move(tree));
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
