// The logarithmic method of Atramentov & LaValle (2002), thesis §2.7: static kd-trees
// kept like the digits of a binary counter, so that insertion never rebalances a tree.
//
// The newest points, fewer than buffer_capacity, sit in a brute-force buffer (for a few
// dozen points a scan beats a tree). When the buffer fills, it and the trees of levels
// 0, 1, ... up to the first empty level j are merged into one tree at level j, which
// holds at most buffer_capacity * 2^j points; each point thus takes part in O(log n)
// rebuilds, and a query searches O(log n) balanced trees.
//
// Removal from the buffer is immediate; removal from a tree is lazy: the point becomes a
// tombstone (NaN coordinates, which no query matches) and is dropped at the next merge
// that takes its tree. When tombstones outnumber half the live points, everything is
// rebuilt from the live points, which keeps queries and memory proportional to them at
// an amortised O(log n) rebuilds per removal.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "geometry/nearest/brute_force_nearest.h"

namespace replan::geometry {

// A balanced kd-tree over a fixed set of points, stored flat: the points in tree order,
// every subtree a contiguous range of slots, and the splits in heap order (node k has
// children 2k+1 and 2k+2). Each range is halved at its median on the axis along which
// its points spread widest, down to leaf buckets of at most leaf_size points. Points can
// become tombstones but cannot be added.
class StaticKdTree {
 public:
  static constexpr std::size_t leaf_size = 16;

  // `handle` is the owner's name for the point's bookkeeping, carried to its slot.
  struct Entry {
    Point point;
    std::size_t id;
    std::size_t handle;
  };

  // Replaces the contents with `entries`, which it reorders into tree order: afterwards
  // slot i holds entries[i].
  void build(std::span<Entry> entries);
  void clear();

  bool empty() const { return points_.size() == 0; }
  std::size_t slot_count() const { return points_.size(); }
  std::size_t tombstone_count() const { return tombstones_; }
  std::size_t handle(std::size_t slot) const { return handles_[slot]; }
  void make_tombstone(std::size_t slot);
  // Appends the points that are not tombstones.
  void append_live_entries(std::vector<Entry>& out) const;

  // Both add the points whose distance they computed to `visited`.
  void nearest(Point query, NearestCandidate& best, std::uint64_t& visited) const;
  void within(Point query, double squared_radius, std::vector<std::size_t>& out, std::uint64_t& visited) const;

 private:
  struct Split {
    double value = 0;
    int axis = 0;  // 0 splits x, 1 splits y
  };

  // A lower bound on the distance from the query to a cell, per axis. Left uninitialised
  // by default so that a search's stack of pending cells costs nothing to set up.
  struct CellGap {
    double x;
    double y;
    double squared() const { return x * x + y * y; }
  };

  void build_node(std::size_t node, std::span<Entry> entries);
  void within_in(std::size_t node, std::size_t begin, std::size_t end, Point query, double squared_radius, CellGap gap,
                 std::vector<std::size_t>& out, std::uint64_t& visited) const;
  CellGap gap_to_bounds(Point query) const;

  PointColumns points_;
  std::vector<std::size_t> handles_;
  std::vector<Split> splits_;
  Box bounds_;  // of the points at build time, tombstones included
  std::size_t tombstones_ = 0;
};

class LogarithmicNearest final : public NearestNeighbors {
 public:
  // Chosen by benchmark: a smaller buffer makes more trees to search.
  static constexpr std::size_t buffer_capacity = 64;

  explicit LogarithmicNearest(LookupCounter& counter) : NearestNeighbors(counter) {}

  void insert(std::size_t id, Point point) override;
  // Builds one tree from the items, the buffer and as many of the smallest trees as it
  // takes to fit a level, instead of merging a buffer at a time.
  void insert_many(std::span<const IdentifiedPoint> items) override;
  void remove(std::size_t id) override;
  std::size_t size() const override { return size_; }
  void clear() override;

 private:
  // Where a point is stored: a slot of the buffer or of the tree at `level`.
  struct Location {
    std::size_t level;
    std::size_t slot;
  };
  static constexpr std::size_t in_buffer = static_cast<std::size_t>(-1);

  std::optional<std::size_t> find_nearest(Point query) const override;
  void find_within_radius(Point query, double radius, std::vector<std::size_t>& out) const override;

  std::size_t new_handle(std::size_t id);
  // The slot holding `id`'s handle, no_handle if `id` is absent; nullptr if `id` is large
  // and absent.
  std::size_t* handle_of(std::size_t id);
  void forget_id(std::size_t id);
  void merge_buffer_into_trees();
  void rebuild_without_tombstones();
  void move_buffer_into(std::vector<StaticKdTree::Entry>& entries);
  void append_to_buffer(const StaticKdTree::Entry& entry);
  void build_level(std::size_t level, std::span<StaticKdTree::Entry> entries);

  PointColumns buffer_;
  std::vector<std::size_t> buffer_handles_;
  std::vector<StaticKdTree> levels_;  // levels_[j] empty or built from <= capacity * 2^j
  std::size_t tombstones_ = 0;        // over all levels

  // A handle names a point's Location for as long as the point is stored, so a merge
  // updates a dense array rather than a hash map. Planners number their points densely
  // from 0, so the ids below dense_id_limit find their handles in an array (a hash map's
  // allocation per point cost more than the tree builds); larger ids, in a hash map.
  static constexpr std::size_t dense_id_limit = std::size_t{1} << 20;
  static constexpr std::size_t no_handle = static_cast<std::size_t>(-1);
  std::vector<std::size_t> handle_by_small_id_;  // no_handle where absent
  std::unordered_map<std::size_t, std::size_t> handle_by_large_id_;
  std::size_t size_ = 0;
  std::vector<Location> location_by_handle_;
  std::vector<std::size_t> free_handles_;

  std::vector<StaticKdTree::Entry> merge_scratch_;  // reused so merges do not allocate
};

}  // namespace replan::geometry
