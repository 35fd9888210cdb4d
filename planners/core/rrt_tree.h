// A rapidly-exploring tree: nodes with parent and child links, and a nearest-neighbour
// index over the nodes that counts the look-ups. Nodes can be removed with their
// subtrees (DRRT, MP-RRT) and the tree re-rooted; node ids are never reused, so an id
// names one point until the owner compacts the tree.
//
// Compaction renumbers the live nodes densely, keeping their order, so that a tree that
// keeps losing and regaining nodes (MP-RRT's start tree, cut and merged every tick) has
// storage for its live nodes rather than for every id it ever gave. The index keeps the
// ids the nodes were added under, so it sees exactly what it would without compaction,
// and ties still go to the node added first.
//
// A tree may also keep, for each node, a box holding every edge of the node's subtree,
// the node's own edge from its parent included: a walk that looks for edges meeting some
// region then skips each subtree whose box meets none. The boxes are kept as supersets,
// each holding its children's: they grow as nodes are added, are recomputed along the
// path a re-rooting reverses, and do not shrink when nodes are removed. Like the index,
// they learn of new nodes at the next question, all at once, so that a copied subtree
// grows its ancestors' boxes once rather than once per node.
//
// The index learns of new nodes at the next query, all at once: copying a subtree in
// (MP-RRT grafts whole trees every tick) then costs one bulk insertion rather than one
// per node, and a tree that is never queried (MP-RRT's forest) or a node removed before
// the next query costs the index nothing. Queries answer as if every node had been
// inserted when added, since the index's answers do not depend on insertion order.
#pragma once

#include <cstddef>
#include <iterator>
#include <memory>
#include <vector>

#include "geometry/exact/primitives.h"
#include "geometry/nearest/nearest_neighbors.h"

namespace replan::planners {

enum class SubtreeExtents { not_kept, kept };

// A node copied from one tree into another: its id in each.
struct GraftedNode {
  std::size_t source;
  std::size_t target;
};

class RrtTree {
  struct Links;

 public:
  static constexpr std::size_t no_parent = static_cast<std::size_t>(-1);

  // A node's children, in the order they were attached.
  class Children {
   public:
    class iterator {
     public:
      using iterator_category = std::forward_iterator_tag;
      using value_type = std::size_t;
      using difference_type = std::ptrdiff_t;
      using pointer = const std::size_t*;
      using reference = std::size_t;
      iterator() = default;
      iterator(const Links* links, std::size_t node) : links_(links), node_(node) {}
      std::size_t operator*() const { return node_; }
      iterator& operator++();
      iterator operator++(int) {
        iterator before = *this;
        ++*this;
        return before;
      }
      friend bool operator==(const iterator& a, const iterator& b) { return a.node_ == b.node_; }

     private:
      const Links* links_ = nullptr;
      std::size_t node_ = no_parent;
    };

    Children(const Links* links, std::size_t first) : links_(links), first_(first) {}
    iterator begin() const { return {links_, first_}; }
    iterator end() const { return {links_, no_parent}; }
    bool empty() const { return first_ == no_parent; }

   private:
    const Links* links_;
    std::size_t first_;
  };

  RrtTree(geometry::Point root, geometry::NearestNeighborsKind kind, geometry::LookupCounter& lookups,
          SubtreeExtents extents = SubtreeExtents::not_kept);

  // Empties the tree down to a new root, as if newly built, keeping only the capacity of
  // its storage: a tree recycled so spares the allocations and page faults of a new one.
  // An index of the same kind is emptied rather than replaced, as every kind's clear()
  // leaves it laid out as a new one would be.
  void restart(geometry::Point root, geometry::NearestNeighborsKind kind, SubtreeExtents extents);
  std::size_t add(geometry::Point point, std::size_t parent);
  // Copies the descendants of `source_node` of `source`, another tree, below `attach`, a
  // node standing for `source_node` (at its point), with their edges: the same nodes, ids,
  // links and boxes as adding them one by one breadth first, children in order, would
  // give, with the storage grown once. Returns the copied nodes with their ids in this tree, parents
  // before children, `source_node` first (as `attach`).
  std::vector<GraftedNode> graft(std::size_t attach, const RrtTree& source, std::size_t source_node);
  // Makes room for `count` more nodes, so that adding them does not reallocate.
  void reserve(std::size_t count);
  // Removes `node` and its descendants; returns them, `node` first. The root can be
  // removed only with the whole tree.
  std::vector<std::size_t> remove_subtree(std::size_t node);
  // Makes `node` the root by reversing the parent links on its way to the old root.
  void reroot(std::size_t node);
  // Renumbers the live nodes 0 .. size() - 1 in the order of their ids; returns each old
  // id's new id, no_parent for the removed ones.
  std::vector<std::size_t> compact();

  std::size_t root() const { return root_; }
  // Ids run from 0 to id_bound() - 1; some may have been removed.
  std::size_t id_bound() const { return points_.size(); }
  std::size_t size() const { return live_count_; }
  std::size_t removed_count() const { return points_.size() - live_count_; }
  SubtreeExtents subtree_extents() const { return keeps_extents_ ? SubtreeExtents::kept : SubtreeExtents::not_kept; }
  // Holds every edge of `node`'s subtree and the edge from its parent; only if kept.
  const geometry::Box& subtree_extent(std::size_t node) const {
    extend_by_new_nodes();
    return extents_[node];
  }
  bool contains(std::size_t node) const { return node < alive_.size() && alive_[node]; }
  geometry::Point point(std::size_t node) const { return points_[node]; }
  std::size_t parent(std::size_t node) const { return parents_[node]; }
  Children children(std::size_t node) const { return {links_.data(), links_[node].first_child}; }
  // The node closest to `query` (ties to the smallest id). Counts one look-up.
  std::size_t nearest(geometry::Point query) const {
    index_new_nodes();
    return node_of_key(*index_->nearest(query));
  }
  // Nodes within `radius` of `query`, ascending. Counts one look-up.
  std::vector<std::size_t> within(geometry::Point query, double radius) const;
  // The points from `node` up to the root, `node` first.
  std::vector<geometry::Point> branch(std::size_t node) const;
  // `node` and its descendants, `node` first, parents before children.
  std::vector<std::size_t> subtree(std::size_t node) const;
  void append_edges(std::vector<geometry::Segment>& out) const;

 private:
  // Sibling lists threaded through the nodes: no allocation per node, and a child leaves
  // its parent in constant time.
  struct Links {
    std::size_t first_child = no_parent;
    std::size_t last_child = no_parent;
    std::size_t next_sibling = no_parent;
    std::size_t previous_sibling = no_parent;
  };

  void attach_to_parent(std::size_t node, std::size_t parent);
  void detach_from_parent(std::size_t node);
  // Inserts the live nodes added since the last query into the index.
  void index_new_nodes() const;
  // Constant time for the nodes added since the last compaction (all of them in a tree
  // never compacted), a binary search over the older ones.
  std::size_t node_of_key(std::size_t key) const;
  // Grows the boxes by the nodes added since the last question.
  void extend_by_new_nodes() const;
  // From the points of `node` and its parent and its children's boxes.
  void recompute_extent(std::size_t node);

  std::vector<geometry::Point> points_;
  std::vector<std::size_t> parents_;
  std::vector<Links> links_;
  std::vector<char> alive_;  // not vector<bool>: a byte is cheaper to append and read
  // The node's id in the index: the id it was added under, ascending with the node ids.
  std::vector<std::size_t> keys_;
  std::size_t next_key_ = 0;
  // The nodes added since the last compaction have consecutive keys from this one, and
  // ids from compacted_count_: below it, the keys have gaps where nodes were removed.
  std::size_t first_uncompacted_key_ = 0;
  std::size_t compacted_count_ = 0;
  std::size_t live_count_ = 0;
  bool keeps_extents_;
  // Empty unless kept. At and above extended_bound_, a node's box holds only its own edge
  // and its ancestors' do not hold it yet. Mutable as the boxes are a cache, like the index.
  mutable std::vector<geometry::Box> extents_;
  mutable std::size_t extended_bound_ = 0;
  std::size_t root_ = 0;
  geometry::NearestNeighborsKind index_kind_;
  std::unique_ptr<geometry::NearestNeighbors> index_;
  // Nodes below this id are in the index if live; the others wait for the next query.
  // Mutable as the index is a cache of the nodes, filled by const queries.
  mutable std::size_t indexed_bound_ = 0;
  mutable std::vector<geometry::IdentifiedPoint> to_index_;  // kept for its capacity
};

inline RrtTree::Children::iterator& RrtTree::Children::iterator::operator++() {
  node_ = links_[node_].next_sibling;
  return *this;
}

}  // namespace replan::planners
