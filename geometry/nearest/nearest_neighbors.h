// Nearest-neighbour indices over a planner's tree nodes, behind one interface so that a
// planner runs unchanged on any of them and their costs can be compared (thesis §2.7).
//
// Items are (id, point) pairs; the caller picks the ids (a tree's node index, say), and an
// id is in an index at most once. Every index gives exactly the same answers: distances
// are compared as squared Euclidean distances computed in double as dx * dx + dy * dy,
// nearest() breaks ties by the smallest id, and within_radius() lists ids in ascending
// order. Coordinates, of items and of queries, must be finite.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "geometry/exact/primitives.h"

namespace replan::geometry {

// The thesis's N.N. metric: one look-up per nearest() or within_radius() call, whatever
// the index and however many points it examines. An index holds its counter by pointer
// and does not own it, so a planner with several indices (one per tree, say) gives them
// all the same counter and reads one total; the counter must outlive its indices.
struct LookupCounter {
  std::uint64_t lookups = 0;
  // The primitive work behind them: stored points whose distance to the query a look-up
  // computed (a vectorised pass over a block counts each point of it).
  std::uint64_t points_visited = 0;
};

struct IdentifiedPoint {
  std::size_t id;
  Point point;
};

class NearestNeighbors {
 public:
  explicit NearestNeighbors(LookupCounter& counter) : counter_(&counter) {}
  virtual ~NearestNeighbors() = default;
  NearestNeighbors(const NearestNeighbors&) = delete;
  NearestNeighbors& operator=(const NearestNeighbors&) = delete;

  // Throws std::invalid_argument if `id` is already in the index.
  virtual void insert(std::size_t id, Point point) = 0;
  // Inserts every item, as insert() one after another would; an index that builds faster
  // from many points at once does so. Throws std::invalid_argument, inserting none, if an
  // id is already in the index or repeated among the items.
  virtual void insert_many(std::span<const IdentifiedPoint> items);
  // Throws std::invalid_argument if `id` is not in the index.
  virtual void remove(std::size_t id) = 0;
  virtual std::size_t size() const = 0;
  bool empty() const { return size() == 0; }
  // Removes every item. The counter keeps its count: it belongs to the planner.
  virtual void clear() = 0;

  // The id of the item closest to `query`, the smallest id among equally close items;
  // nullopt if the index is empty. Counts one look-up.
  std::optional<std::size_t> nearest(Point query) const {
    ++counter_->lookups;
    return find_nearest(query);
  }

  // Replaces the contents of `out` with the ids of the items at distance <= radius
  // (a closed disc), in ascending order. A negative or NaN radius matches nothing.
  // Counts one look-up. `out` is a parameter so a caller can reuse its capacity.
  void within_radius(Point query, double radius, std::vector<std::size_t>& out) const;

  LookupCounter& counter() const { return *counter_; }

 private:
  // Also called on an empty index.
  virtual std::optional<std::size_t> find_nearest(Point query) const = 0;
  // Appends the matching ids in any order; radius >= 0 and `out` is empty.
  virtual void find_within_radius(Point query, double radius, std::vector<std::size_t>& out) const = 0;

  LookupCounter* counter_;
};

enum class NearestNeighborsKind {
  brute_force,  // scans every point: the baseline
  kd_tree,      // CGAL's Kd_tree, rebuilt on the first query after an insertion
  logarithmic,  // Atramentov & LaValle's vector of static kd-trees
  bucket_grid,  // a uniform grid of buckets over the points' box, relaid as they grow
};

// "brute-force", "kd-tree", "logarithmic", "bucket-grid".
std::string_view to_string(NearestNeighborsKind kind);
// The inverse of to_string(); nullopt for any other name.
std::optional<NearestNeighborsKind> parse_nearest_neighbors_kind(std::string_view name);

std::unique_ptr<NearestNeighbors> make_nearest_neighbors(NearestNeighborsKind kind, LookupCounter& counter);

}  // namespace replan::geometry
