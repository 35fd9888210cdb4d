#include "planners/core/rrt_tree.h"

#include <algorithm>
#include <stdexcept>

namespace replan::planners {

RrtTree::RrtTree(geometry::Point root, geometry::NearestNeighborsKind kind, geometry::LookupCounter& lookups)
    : index_(geometry::make_nearest_neighbors(kind, lookups)) {
  add(root, no_parent);
}

std::size_t RrtTree::add(geometry::Point point, std::size_t parent) {
  if (parent != no_parent && !contains(parent))
    throw std::invalid_argument("RrtTree::add: the parent is not in the tree");
  const std::size_t node = points_.size();
  points_.push_back(point);
  parents_.push_back(parent);
  children_.emplace_back();
  alive_.push_back(true);
  ++live_count_;
  if (parent != no_parent) children_[parent].push_back(node);
  return node;
}

std::vector<std::size_t> RrtTree::remove_subtree(std::size_t node) {
  if (!contains(node)) throw std::invalid_argument("RrtTree::remove_subtree: the node is not in the tree");
  const std::vector<std::size_t> removed = subtree(node);
  detach_from_parent(node);
  for (const std::size_t gone : removed) {
    alive_[gone] = false;
    children_[gone].clear();
    if (gone < indexed_bound_) index_->remove(gone);
  }
  live_count_ -= removed.size();
  return removed;
}

void RrtTree::reroot(std::size_t node) {
  if (!contains(node)) throw std::invalid_argument("RrtTree::reroot: the node is not in the tree");
  std::size_t previous = no_parent;
  std::size_t current = node;
  while (current != no_parent) {
    const std::size_t next = parents_[current];
    detach_from_parent(current);
    parents_[current] = previous;
    if (previous != no_parent) children_[previous].push_back(current);
    previous = current;
    current = next;
  }
  root_ = node;
}

void RrtTree::detach_from_parent(std::size_t node) {
  const std::size_t parent = parents_[node];
  if (parent == no_parent) return;
  auto& siblings = children_[parent];
  siblings.erase(std::find(siblings.begin(), siblings.end(), node));
  parents_[node] = no_parent;
}

void RrtTree::index_new_nodes() const {
  if (indexed_bound_ == points_.size()) return;
  to_index_.clear();
  for (std::size_t node = indexed_bound_; node < points_.size(); ++node) {
    if (alive_[node]) to_index_.push_back({node, points_[node]});
  }
  index_->insert_many(to_index_);
  indexed_bound_ = points_.size();
}

std::vector<std::size_t> RrtTree::within(geometry::Point query, double radius) const {
  index_new_nodes();
  std::vector<std::size_t> found;
  index_->within_radius(query, radius, found);
  return found;
}

std::vector<geometry::Point> RrtTree::branch(std::size_t node) const {
  std::vector<geometry::Point> points;
  for (; node != no_parent; node = parents_[node]) points.push_back(points_[node]);
  return points;
}

std::vector<std::size_t> RrtTree::subtree(std::size_t node) const {
  std::vector<std::size_t> nodes{node};
  if (node == root_) nodes.reserve(live_count_);
  for (std::size_t next = 0; next < nodes.size(); ++next) {
    const auto& below = children_[nodes[next]];
    nodes.insert(nodes.end(), below.begin(), below.end());
  }
  return nodes;
}

void RrtTree::append_edges(std::vector<geometry::Segment>& out) const {
  for (std::size_t node = 0; node < points_.size(); ++node) {
    if (alive_[node] && parents_[node] != no_parent) out.push_back({points_[parents_[node]], points_[node]});
  }
}

}  // namespace replan::planners
