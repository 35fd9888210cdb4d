#include "planners/core/rrt_tree.h"

#include <algorithm>
#include <stdexcept>

#include "geometry/exact/box_ops.h"

namespace replan::planners {

RrtTree::RrtTree(geometry::Point root, geometry::NearestNeighborsKind kind, geometry::LookupCounter& lookups,
                 SubtreeExtents extents)
    : keeps_extents_(extents == SubtreeExtents::kept),
      index_kind_(kind),
      index_(geometry::make_nearest_neighbors(kind, lookups)) {
  add(root, no_parent);
}

void RrtTree::restart(geometry::Point root, geometry::NearestNeighborsKind kind, SubtreeExtents extents) {
  points_.clear();
  parents_.clear();
  links_.clear();
  alive_.clear();
  keys_.clear();
  next_key_ = 0;
  first_uncompacted_key_ = 0;
  compacted_count_ = 0;
  live_count_ = 0;
  keeps_extents_ = extents == SubtreeExtents::kept;
  extents_.clear();
  extended_bound_ = 0;
  root_ = 0;
  if (kind == index_kind_) {
    index_->clear();
  } else {
    index_ = geometry::make_nearest_neighbors(kind, index_->counter());
    index_kind_ = kind;
  }
  indexed_bound_ = 0;
  add(root, no_parent);
}

std::size_t RrtTree::add(geometry::Point point, std::size_t parent) {
  if (parent != no_parent && !contains(parent))
    throw std::invalid_argument("RrtTree::add: the parent is not in the tree");
  const std::size_t node = points_.size();
  points_.push_back(point);
  parents_.push_back(no_parent);
  links_.emplace_back();
  alive_.push_back(true);
  keys_.push_back(next_key_++);
  ++live_count_;
  attach_to_parent(node, parent);
  if (keeps_extents_) {
    extents_.push_back(parent == no_parent ? geometry::Box{point, point}
                                           : geometry::bounding_box(geometry::Segment{points_[parent], point}));
  }
  return node;
}

// The same breadth-first walk as subtree(), which lists each node's children as a run;
// then the copies are written in one pass over storage sized once, each run of children
// linked as consecutive ids and spliced into its parent's list once.
std::vector<GraftedNode> RrtTree::graft(std::size_t attach, const RrtTree& source, std::size_t source_node) {
  if (&source == this) throw std::invalid_argument("RrtTree::graft: a tree cannot graft from itself");
  if (!contains(attach)) throw std::invalid_argument("RrtTree::graft: the attachment is not in the tree");
  if (!source.contains(source_node)) throw std::invalid_argument("RrtTree::graft: the node is not in the source");
  const std::size_t first = points_.size();
  std::vector<GraftedNode> grafted{{source_node, attach}};
  std::vector<std::size_t> parent_of{no_parent};  // by position in `grafted`
  if (source_node == source.root()) {
    grafted.reserve(source.size());
    parent_of.reserve(source.size());
  }
  for (std::size_t next = 0; next < grafted.size(); ++next) {
    for (std::size_t child = source.links_[grafted[next].source].first_child; child != no_parent;
         child = source.links_[child].next_sibling) {
      grafted.push_back({child, first + grafted.size() - 1});
      parent_of.push_back(grafted[next].target);
    }
  }
  const std::size_t count = grafted.size() - 1;
  reserve(count);
  points_.resize(first + count);
  parents_.resize(first + count);
  links_.resize(first + count);
  alive_.resize(first + count, true);
  keys_.resize(first + count);
  if (keeps_extents_) extents_.resize(first + count);
  for (std::size_t position = 1; position <= count; ++position) {
    const std::size_t node = grafted[position].target;
    const std::size_t parent = parent_of[position];
    const bool first_sibling = parent_of[position - 1] != parent;
    const bool last_sibling = position == count || parent_of[position + 1] != parent;
    points_[node] = source.points_[grafted[position].source];
    parents_[node] = parent;
    keys_[node] = next_key_++;
    Links& parent_links = links_[parent];
    links_[node] = {no_parent, no_parent, last_sibling ? no_parent : node + 1,
                    first_sibling ? parent_links.last_child : node - 1};
    if (first_sibling) {
      (parent_links.last_child == no_parent ? parent_links.first_child : links_[parent_links.last_child].next_sibling) =
          node;
    }
    if (last_sibling) parent_links.last_child = node;
    if (keeps_extents_) extents_[node] = geometry::bounding_box(geometry::Segment{points_[parent], points_[node]});
  }
  live_count_ += count;
  return grafted;
}

namespace {

geometry::Box joined(const geometry::Box& box, geometry::Point point) {
  return {{std::min(box.min.x, point.x), std::min(box.min.y, point.y)},
          {std::max(box.max.x, point.x), std::max(box.max.y, point.y)}};
}

geometry::Box joined(const geometry::Box& a, const geometry::Box& b) { return joined(joined(a, b.min), b.max); }

bool holds(const geometry::Box& outer, const geometry::Box& inner) {
  return geometry::contains(outer, inner.min) && geometry::contains(outer, inner.max);
}

}  // namespace

// Newest first: a new node's parent is older (re-rooting extends first), so each new node
// has its new children's boxes by the time it passes its own to its parent. Into an older
// parent, the climb stops at the first box that holds it, as each holds its children's.
void RrtTree::extend_by_new_nodes() const {
  if (!keeps_extents_) return;
  for (std::size_t node = points_.size(); node-- > extended_bound_;) {
    if (!alive_[node]) continue;
    const geometry::Box& box = extents_[node];
    std::size_t above = parents_[node];
    if (above == no_parent) continue;
    if (above >= extended_bound_) {
      extents_[above] = joined(extents_[above], box);
      continue;
    }
    for (; above != no_parent && !holds(extents_[above], box); above = parents_[above]) {
      extents_[above] = joined(extents_[above], box);
    }
  }
  extended_bound_ = points_.size();
}

void RrtTree::recompute_extent(std::size_t node) {
  geometry::Box extent{points_[node], points_[node]};
  if (parents_[node] != no_parent) extent = joined(extent, points_[parents_[node]]);
  for (const std::size_t child : children(node)) extent = joined(extent, extents_[child]);
  extents_[node] = extent;
}

void RrtTree::reserve(std::size_t count) {
  if (points_.size() + count <= points_.capacity()) return;
  // Growing geometrically still, so that many reservations cost no more than adding.
  const std::size_t total = std::max(points_.size() + count, 2 * points_.capacity());
  points_.reserve(total);
  parents_.reserve(total);
  links_.reserve(total);
  alive_.reserve(total);
  keys_.reserve(total);
  if (keeps_extents_) extents_.reserve(total);
}

std::vector<std::size_t> RrtTree::remove_subtree(std::size_t node) {
  if (!contains(node)) throw std::invalid_argument("RrtTree::remove_subtree: the node is not in the tree");
  const std::vector<std::size_t> removed = subtree(node);
  detach_from_parent(node);
  for (const std::size_t gone : removed) {
    alive_[gone] = false;
    links_[gone] = Links{};
    if (gone < indexed_bound_) index_->remove(keys_[gone]);
  }
  live_count_ -= removed.size();
  return removed;
}

void RrtTree::reroot(std::size_t node) {
  if (!contains(node)) throw std::invalid_argument("RrtTree::reroot: the node is not in the tree");
  extend_by_new_nodes();
  std::size_t previous = no_parent;
  std::size_t current = node;
  while (current != no_parent) {
    const std::size_t next = parents_[current];
    detach_from_parent(current);
    attach_to_parent(current, previous);
    previous = current;
    current = next;
  }
  root_ = node;
  // Only the subtrees along the reversed path changed: from the old root, now deepest,
  // up to the new one.
  if (keeps_extents_) {
    for (current = previous; current != no_parent; current = parents_[current]) recompute_extent(current);
  }
}

std::vector<std::size_t> RrtTree::compact() {
  extend_by_new_nodes();
  std::vector<std::size_t> renumbered(points_.size(), no_parent);
  std::size_t live = 0;
  for (std::size_t node = 0; node < points_.size(); ++node) {
    if (alive_[node]) renumbered[node] = live++;
  }
  const auto renumber = [&renumbered](std::size_t node) { return node == no_parent ? no_parent : renumbered[node]; };
  std::size_t new_indexed_bound = 0;
  for (std::size_t node = 0; node < points_.size(); ++node) {
    if (!alive_[node]) continue;
    // New ids never exceed old ones, so moving down in id order overwrites only nodes
    // already moved or removed.
    const std::size_t to = renumbered[node];
    points_[to] = points_[node];
    parents_[to] = renumber(parents_[node]);
    const Links& links = links_[node];
    links_[to] = {renumber(links.first_child), renumber(links.last_child), renumber(links.next_sibling),
                  renumber(links.previous_sibling)};
    keys_[to] = keys_[node];
    if (keeps_extents_) extents_[to] = extents_[node];
    if (node < indexed_bound_) new_indexed_bound = to + 1;
  }
  points_.resize(live);
  parents_.resize(live);
  links_.resize(live);
  keys_.resize(live);
  if (keeps_extents_) extents_.resize(live);
  alive_.assign(live, true);
  root_ = renumbered[root_];
  indexed_bound_ = new_indexed_bound;
  extended_bound_ = live;
  first_uncompacted_key_ = next_key_;
  compacted_count_ = live;
  return renumbered;
}

// The keys ascend with the node ids, removed nodes' included.
std::size_t RrtTree::node_of_key(std::size_t key) const {
  if (key >= first_uncompacted_key_) return compacted_count_ + (key - first_uncompacted_key_);
  const auto compacted_end = keys_.begin() + static_cast<std::ptrdiff_t>(compacted_count_);
  return static_cast<std::size_t>(std::lower_bound(keys_.begin(), compacted_end, key) - keys_.begin());
}

// As the last child, as a list of children appends.
void RrtTree::attach_to_parent(std::size_t node, std::size_t parent) {
  parents_[node] = parent;
  if (parent == no_parent) return;
  Links& parent_links = links_[parent];
  links_[node].previous_sibling = parent_links.last_child;
  links_[node].next_sibling = no_parent;
  if (parent_links.last_child == no_parent) {
    parent_links.first_child = node;
  } else {
    links_[parent_links.last_child].next_sibling = node;
  }
  parent_links.last_child = node;
}

void RrtTree::detach_from_parent(std::size_t node) {
  const std::size_t parent = parents_[node];
  if (parent == no_parent) return;
  Links& links = links_[node];
  Links& parent_links = links_[parent];
  (links.previous_sibling == no_parent ? parent_links.first_child : links_[links.previous_sibling].next_sibling) =
      links.next_sibling;
  (links.next_sibling == no_parent ? parent_links.last_child : links_[links.next_sibling].previous_sibling) =
      links.previous_sibling;
  links.next_sibling = no_parent;
  links.previous_sibling = no_parent;
  parents_[node] = no_parent;
}

void RrtTree::index_new_nodes() const {
  if (indexed_bound_ == points_.size()) return;
  to_index_.clear();
  for (std::size_t node = indexed_bound_; node < points_.size(); ++node) {
    if (alive_[node]) to_index_.push_back({keys_[node], points_[node]});
  }
  index_->insert_many(to_index_);
  indexed_bound_ = points_.size();
}

std::vector<std::size_t> RrtTree::within(geometry::Point query, double radius) const {
  index_new_nodes();
  std::vector<std::size_t> found;
  index_->within_radius(query, radius, found);
  for (std::size_t& node : found) node = node_of_key(node);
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
    for (std::size_t child = links_[nodes[next]].first_child; child != no_parent; child = links_[child].next_sibling) {
      nodes.push_back(child);
    }
  }
  return nodes;
}

void RrtTree::append_edges(std::vector<geometry::Segment>& out) const {
  for (std::size_t node = 0; node < points_.size(); ++node) {
    if (alive_[node] && parents_[node] != no_parent) out.push_back({points_[parents_[node]], points_[node]});
  }
}

}  // namespace replan::planners
