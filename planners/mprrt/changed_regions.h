// Where this tick's changes may block an edge that was free at the last tick: the boxes
// of what moved or appeared, inflated by the robot's half-size as the checker inflates
// obstacles, and a uniform grid over them. PruneAndPrepend asks of every edge of every
// tree whether its bounding box meets one of them; with the grid it looks only at the
// boxes filed under the cells the edge covers, not at every box.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/exact/primitives.h"
#include "planners/core/world_changes.h"

namespace replan::planners {

class ChangedRegions {
 public:
  // Cells of at least 32 units, a moving obstacle of the robot's size inflated covering
  // at most 2 x 2 of them, and at most max_cells_per_side to a side, so that widely
  // spread changes do not make a large grid to clear and walk.
  static constexpr double min_cell_size = 32;
  static constexpr int max_cells_per_side = 64;

  explicit ChangedRegions(std::vector<geometry::Box> regions);
  ChangedRegions(const WorldChanges& changes, double robot_half_size);

  bool empty() const { return regions_.empty(); }
  // True if `box` overlaps (closed boxes) at least one region: the same answer as testing
  // every region.
  bool meet(const geometry::Box& box) const;

 private:
  struct CellRange {
    int first_column, last_column, first_row, last_row;
  };
  // In the header so that meet(), called for every edge and subtree box a walk tests,
  // inlines them.
  CellRange cells_of(const geometry::Box& box) const {
    return {cell_of(box.min.x, extent_.min.x, columns_), cell_of(box.max.x, extent_.min.x, columns_),
            cell_of(box.min.y, extent_.min.y, rows_), cell_of(box.max.y, extent_.min.y, rows_)};
  }
  // One monotone mapping for filing and asking, clamped to the grid: two boxes that overlap
  // share a point, whose cell is in both boxes' ranges, so the grid loses no overlap. The
  // conversion truncates, which for the positive offsets left is the floor.
  int cell_of(double value, double origin, int count) const {
    const double cell = (value - origin) * inverse_cell_size_;
    if (!(cell > 0)) return 0;
    return cell >= count ? count - 1 : static_cast<int>(cell);
  }

  std::vector<geometry::Box> regions_;
  geometry::Box extent_{};  // of all the regions
  double inverse_cell_size_ = 0;
  int columns_ = 0;
  int rows_ = 0;
  // Cell (column, row) lists regions_[filed_[cell_starts_[c]] .. filed_[cell_starts_[c + 1]]),
  // c = row * columns_ + column.
  std::vector<std::size_t> cell_starts_;
  std::vector<std::size_t> filed_;
  // Bit `column` of row_occupied_[row] is set if the cell holds a region (a row has at most
  // max_cells_per_side = 64 cells): a box over empty cells, most of those a walk tests that
  // meet no region, is answered a row at a time.
  std::vector<std::uint64_t> row_occupied_;
};

}  // namespace replan::planners
