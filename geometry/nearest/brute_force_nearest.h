// Brute force: a query examines every point. It is the baseline the trees are measured
// against and the fastest index for a few hundred points. Its scanning kernel,
// PointColumns, also serves the logarithmic method's leaf buckets and newest points.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "geometry/nearest/nearest_neighbors.h"

namespace replan::geometry {

// The best item a nearest search has met so far: least squared distance, then least id.
struct NearestCandidate {
  double squared_distance = std::numeric_limits<double>::infinity();
  std::size_t id = 0;
  bool found = false;

  void offer(double candidate_squared_distance, std::size_t candidate_id) {
    if (candidate_squared_distance < squared_distance ||
        (candidate_squared_distance == squared_distance && (!found || candidate_id < id))) {
      squared_distance = candidate_squared_distance;
      id = candidate_id;
      found = true;
    }
  }
};

// Points stored as parallel columns (structure of arrays) so the distance loop
// vectorises. A point with NaN coordinates is a tombstone: its squared distance is NaN,
// which fails every comparison, so it is never nearest nor within any radius.
class PointColumns {
 public:
  std::size_t size() const { return ids_.size(); }
  std::size_t id(std::size_t slot) const { return ids_[slot]; }
  Point point(std::size_t slot) const { return {xs_[slot], ys_[slot]}; }
  bool is_tombstone(std::size_t slot) const { return std::isnan(xs_[slot]); }

  void reserve(std::size_t count) {
    xs_.reserve(count);
    ys_.reserve(count);
    ids_.reserve(count);
  }
  void push_back(std::size_t id, Point point) {
    xs_.push_back(point.x);
    ys_.push_back(point.y);
    ids_.push_back(id);
  }
  // Moves the last point into `slot`; whoever maps ids to slots must follow it.
  void swap_remove(std::size_t slot) {
    xs_[slot] = xs_.back();
    ys_[slot] = ys_.back();
    ids_[slot] = ids_.back();
    xs_.pop_back();
    ys_.pop_back();
    ids_.pop_back();
  }
  void make_tombstone(std::size_t slot) {
    xs_[slot] = std::numeric_limits<double>::quiet_NaN();
    ys_[slot] = std::numeric_limits<double>::quiet_NaN();
  }
  void clear() {
    xs_.clear();
    ys_.clear();
    ids_.clear();
  }

  // Offers the points in slots [begin, end) to `best`; adds them to `visited`.
  void scan_nearest(std::size_t begin, std::size_t end, Point query, NearestCandidate& best,
                    std::uint64_t& visited) const;
  // Appends the ids of the points in slots [begin, end) at squared distance <= bound; adds
  // them to `visited`.
  void scan_within(std::size_t begin, std::size_t end, Point query, double squared_bound, std::vector<std::size_t>& out,
                   std::uint64_t& visited) const;

 private:
  // Most blocks hold nothing as close as the bound; a branch-free pass that computes the
  // least squared distance of a block, two points at a time, tells so, and only the other
  // blocks are looked at point by point.
  static constexpr std::size_t block_size = 64;

  // Two points at once, for the compiler to vectorise (GCC's and Clang's vector extension).
  using Pair = double __attribute__((vector_size(2 * sizeof(double))));

  // The squared distances of slots `slot` and `slot + 1`. The passes over a block compute
  // every distance by this or by squared_distance() for the same slots, so a point's
  // distance is the same number in each pass.
  Pair squared_distances(std::size_t slot, Point query) const {
    const Pair dx = Pair{xs_[slot], xs_[slot + 1]} - Pair{query.x, query.x};
    const Pair dy = Pair{ys_[slot], ys_[slot + 1]} - Pair{query.y, query.y};
    return dx * dx + dy * dy;
  }
  double squared_distance(std::size_t slot, Point query) const {
    const double dx = xs_[slot] - query.x;
    const double dy = ys_[slot] - query.y;
    return dx * dx + dy * dy;
  }

  // The least squared distance from the query over the slots [begin, end), tombstones
  // skipped; infinity if there is none.
  double least_squared_distance(std::size_t begin, std::size_t end, Point query) const {
    constexpr double infinity = std::numeric_limits<double>::infinity();
    Pair least{infinity, infinity};
    std::size_t slot = begin;
    for (; slot + 2 <= end; slot += 2) {
      const Pair candidate = squared_distances(slot, query);
      least = candidate < least ? candidate : least;  // NaN compares false: skips tombstones
    }
    double result = least[1] < least[0] ? least[1] : least[0];
    if (slot < end) {
      const double candidate = squared_distance(slot, query);
      result = candidate < result ? candidate : result;
    }
    return result;
  }

  std::vector<double> xs_;
  std::vector<double> ys_;
  std::vector<std::size_t> ids_;
};

// Defined here so the trees' leaf scans inline.
inline void PointColumns::scan_nearest(std::size_t begin, std::size_t end, Point query, NearestCandidate& best,
                                       std::uint64_t& visited) const {
  visited += end - begin;
  for (std::size_t block = begin; block < end; block += block_size) {
    const std::size_t block_end = std::min(end, block + block_size);
    const double least = least_squared_distance(block, block_end, query);
    if (!(least <= best.squared_distance)) continue;
    // Only points at exactly the least distance can win; usually there is one.
    const Pair least_pair{least, least};
    std::size_t slot = block;
    for (; slot + 2 <= block_end; slot += 2) {
      const auto equal = squared_distances(slot, query) == least_pair;
      if (equal[0] != 0) best.offer(least, ids_[slot]);
      if (equal[1] != 0) best.offer(least, ids_[slot + 1]);
    }
    if (slot < block_end && squared_distance(slot, query) == least) best.offer(least, ids_[slot]);
  }
}

inline void PointColumns::scan_within(std::size_t begin, std::size_t end, Point query, double squared_bound,
                                      std::vector<std::size_t>& out, std::uint64_t& visited) const {
  visited += end - begin;
  for (std::size_t block = begin; block < end; block += block_size) {
    const std::size_t block_end = std::min(end, block + block_size);
    if (!(least_squared_distance(block, block_end, query) <= squared_bound)) continue;
    for (std::size_t slot = block; slot < block_end; ++slot) {
      if (squared_distance(slot, query) <= squared_bound) out.push_back(ids_[slot]);
    }
  }
}

class BruteForceNearest final : public NearestNeighbors {
 public:
  explicit BruteForceNearest(LookupCounter& counter) : NearestNeighbors(counter) {}

  void insert(std::size_t id, Point point) override;
  void remove(std::size_t id) override;
  std::size_t size() const override { return points_.size(); }
  void clear() override;

 private:
  std::optional<std::size_t> find_nearest(Point query) const override;
  void find_within_radius(Point query, double radius, std::vector<std::size_t>& out) const override;

  PointColumns points_;  // contiguous, in no particular order
  std::unordered_map<std::size_t, std::size_t> slot_by_id_;
};

}  // namespace replan::geometry
