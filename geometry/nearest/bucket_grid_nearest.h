// A uniform grid of buckets over the points, for the trees of a few hundred to a few
// thousand nodes that an RRT grows in 2D: insertion links a point into its cell in O(1),
// and a query looks at the cells around it, nearest first.
//
// The grid covers the bounding box of the points it was last laid out for, with about
// target_load points per cell; the outermost cells reach to infinity, so every point has a
// cell however far it lies. The layout is redone (O(n)) when the points have doubled since
// the last one, or when half as many as were then laid out have since landed outside its
// box, or when fewer than a quarter remain; each point pays O(1) amortised re-layouts and
// the cells stay about as full as planned while a tree grows outwards. It is fast when the
// points fill their box and queries land near them, and slow when a few points are strung
// across a mostly empty box and queries fall far from them, as in `replan bench`'s race
// (data/reference/ompl-race.md).
//
// Cell boundaries are stored as doubles and a point's cell is decided by comparison with
// them, so every point of a cell lies between its stored boundaries exactly. A query
// prunes a cell only when the squared gap computed to those boundaries exceeds the best
// squared distance; rounding is monotone, so that never loses the nearest point nor a tie
// that a smaller id wins, and the answers are those of a full scan.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/nearest/brute_force_nearest.h"

namespace replan::geometry {

class BucketGridNearest final : public NearestNeighbors {
 public:
  // Fuller cells scan more points, emptier ones visit more cells; 2 and 6 measured alike in
  // `replan bench`, and 2 suits a tree that fills its box.
  static constexpr double target_load = 2;
  // Below this many points one cell is as fast as any grid.
  static constexpr std::size_t first_layout_size = 32;

  explicit BucketGridNearest(LookupCounter& counter);

  // Ids index a dense table, so memory grows with the largest id: made for ids that count
  // up from 0, as a tree's node ids do.
  void insert(std::size_t id, Point point) override;
  void remove(std::size_t id) override;
  std::size_t size() const override { return xs_.size(); }
  void clear() override;

 private:
  static constexpr std::uint32_t none = static_cast<std::uint32_t>(-1);

  std::optional<std::size_t> find_nearest(Point query) const override;
  void find_within_radius(Point query, double radius, std::vector<std::size_t>& out) const override;

  void lay_out();
  static std::size_t band_of(double coordinate, const std::vector<double>& boundaries, double origin, double width);
  std::size_t cell_of(Point point) const;
  void link(std::size_t slot);
  void unlink(std::size_t slot);
  // The computed gap from the query to a column's (or row's) points along its axis: a
  // lower bound, 0 for the query's own band.
  static double gap(double query, const std::vector<double>& boundaries, std::size_t band, std::size_t query_band);
  // Offers the points of the cell to `best` unless the cell's gap rules them all out,
  // adding those it offers to `visited`.
  void scan_nearest_cell(std::size_t column, std::size_t row, double gap_x, double gap_y, Point query,
                         NearestCandidate& best, std::uint64_t& visited) const;

  // Slots are dense; a removal moves the last slot into the hole.
  std::vector<double> xs_, ys_;
  std::vector<std::size_t> ids_;
  std::vector<std::uint32_t> next_in_cell_;  // the cell's list, by slot
  std::vector<std::uint32_t> cell_of_slot_;
  std::vector<std::uint32_t> slot_by_id_;  // `none` for absent ids

  // Column c holds x in [column_bounds_[c], column_bounds_[c + 1]), the first and last
  // bounds being -inf and +inf; rows likewise in y.
  std::vector<double> column_bounds_, row_bounds_;
  double origin_x_ = 0, origin_y_ = 0, cell_width_ = 1;
  std::size_t columns_ = 1, rows_ = 1;
  std::vector<std::uint32_t> cell_heads_;  // first slot of each cell, row-major
  Box laid_out_box_{};                     // the points' box at the last layout
  std::size_t laid_out_size_ = 0;
  std::size_t outside_since_layout_ = 0;
};

}  // namespace replan::geometry
