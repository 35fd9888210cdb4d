// CGAL's Kd_tree behind the common interface: the library baseline.
//
// Kd_tree discards its structure on every insertion and rebuilds it, in O(n log n), on
// the next query, so an RRT's insert-then-query loop pays a full rebuild per step. The
// logarithmic method exists to avoid exactly that.
//
// Removal uses Kd_tree::remove, which unlinks the point from the built tree without a
// rebuild (the tree is built first if an insertion has invalidated it). Nearest queries
// use CGAL's incremental search and read on past the first answer while the distance
// ties, to return the smallest id.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "geometry/nearest/nearest_neighbors.h"

namespace replan::geometry {

class KdTreeNearest final : public NearestNeighbors {
 public:
  explicit KdTreeNearest(LookupCounter& counter);
  ~KdTreeNearest() override;

  void insert(std::size_t id, Point point) override;
  void remove(std::size_t id) override;
  std::size_t size() const override;
  void clear() override;

 private:
  std::optional<std::size_t> find_nearest(Point query) const override;
  void find_within_radius(Point query, double radius, std::vector<std::size_t>& out) const override;

  struct Impl;  // keeps CGAL's templates out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace replan::geometry
