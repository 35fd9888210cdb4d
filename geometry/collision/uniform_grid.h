// The geometry of a uniform grid over a box: which cells a box is filed under and which
// cells a segment may cross, walked from the segment's source.
//
// Culling is exact: a box is filed under every cell its extent maps to, a query visits
// every cell its extent (per row, for a segment) maps to, and both use the same monotone
// double mapping, so a box that truly meets a query always shares a visited cell with it.
// The row walk widens each row's range by one cell, far more than its rounding error.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "geometry/exact/box_ops.h"

namespace replan::geometry {

struct CellRange {
  int first_column, last_column, first_row, last_row;
  bool operator==(const CellRange&) const = default;
};

// One row of a segment's walk: the columns it may cross there, walked from `first_column`
// to `last_column` when `column_step` is 1 and back when it is -1.
struct RowWalk {
  int row;
  int first_column, last_column;
  int column_step;
  bool last_row;  // the last row walked
};

class UniformGrid {
 public:
  // `domain` is the region the grid spans; anything beyond it maps to the edge cells,
  // which stays correct, only slower. Throws std::invalid_argument on a bad domain or size.
  UniformGrid(const Box& domain, double cell_size);

  std::size_t cell_count() const { return static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_); }
  std::size_t cell_index(int column, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column);
  }
  std::size_t cell_index(Point p) const { return cell_index(column_of(p.x), row_of(p.y)); }
  CellRange cells_of(const Box& box) const {
    return {column_of(box.min.x), column_of(box.max.x), row_of(box.min.y), row_of(box.max.y)};
  }
  // Calls `f(cell index)` for every cell of the range.
  template <class F>
  void for_each_cell(const CellRange& range, F&& f) const {
    for (int row = range.first_row; row <= range.last_row; ++row) {
      for (int column = range.first_column; column <= range.last_column; ++column) f(cell_index(column, row));
    }
  }

  // Calls `visit_cell(cell index)` for every cell the segment may cross, until it returns
  // true, and after each cell `cell_done(bound)`, where `bound` is a lower bound on the
  // entry parameter of every point of the segment in a cell not visited yet (with a margin
  // of half a cell, far above rounding); `cell_done` returning true stops the walk too.
  // Returns whether it stopped.
  //
  // A box the segment meets is filed in the cell of its entry point, and that cell is
  // visited (the row and column mappings are monotone), so a box not yet visited enters
  // beyond the cells walked so far. Cells are walked row by row from the source's side,
  // and within a row column by column from the source's side: past the boundary at the
  // middle of the current row (or column), whatever the rounding of the mapping.
  template <class VisitCell, class CellDone>
  bool walk(const Segment& s, VisitCell&& visit_cell, CellDone&& cell_done) const;

  // The same walk a row at a time: calls `visit_row(const RowWalk&)` for each row in
  // walk order until it returns true, for callers that scan a row's cells as one run.
  // Returns whether it stopped.
  template <class VisitRow>
  bool walk_rows(const Segment& s, VisitRow&& visit_row) const;
  // The bound walk() gives cell_done after `column` of `row`: none of the segment's points
  // in a cell walked later enters sooner.
  double bound_after(const Segment& s, const RowWalk& row, int column) const {
    constexpr double no_bound = std::numeric_limits<double>::infinity();
    // Computed here, not per row walked: only a caller that may stop early pays for it.
    const double later_rows_bound =
        row.last_row ? no_bound : beyond_middle(row.row, domain_.min.y, s.source.y, s.target.y - s.source.y);
    const int final_column = row.column_step > 0 ? row.last_column : row.first_column;
    const double later_columns_bound =
        column == final_column ? no_bound : beyond_middle(column, domain_.min.x, s.source.x, s.target.x - s.source.x);
    return std::min(later_rows_bound, later_columns_bound);
  }

  double cell_size() const { return cell_size_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }

 private:
  // The parameter along the segment (from `from`, moving by `delta`) of the middle of `cell`.
  double beyond_middle(int cell, double origin, double from, double delta) const {
    return (origin + (cell + 0.5) * cell_size_ - from) / delta;
  }

  int column_of(double x) const { return cell_of(x, domain_.min.x, columns_); }
  int row_of(double y) const { return cell_of(y, domain_.min.y, rows_); }
  // floor((v - origin) / cell size), clamped to the grid. Without a floor instruction in
  // the baseline instruction set, the comparisons do it: floor(q) > 0 exactly when q >= 1,
  // and truncation is floor for positive q.
  int cell_of(double v, double origin, int count) const {
    const double cell = (v - origin) * inverse_cell_size_;
    if (!(cell >= 1)) return 0;  // also catches NaN
    return cell >= count ? count - 1 : static_cast<int>(cell);
  }

  Box domain_;
  double cell_size_;
  double inverse_cell_size_;
  int columns_;
  int rows_;
};

template <class VisitCell, class CellDone>
bool UniformGrid::walk(const Segment& s, VisitCell&& visit_cell, CellDone&& cell_done) const {
  return walk_rows(s, [&](const RowWalk& row) {
    for (int column = row.column_step > 0 ? row.first_column : row.last_column;
         column >= row.first_column && column <= row.last_column; column += row.column_step) {
      if (visit_cell(cell_index(column, row.row))) return true;
      if (cell_done(bound_after(s, row, column))) return true;
    }
    return false;
  });
}

template <class VisitRow>
bool UniformGrid::walk_rows(const Segment& s, VisitRow&& visit_row) const {
  const CellRange range = cells_of(bounding_box(s));
  // A segment inside one cell (common for short motions) needs no row arithmetic.
  if (range.first_row == range.last_row && range.first_column == range.last_column) {
    return visit_row(RowWalk{range.first_row, range.first_column, range.first_column, 1, true});
  }
  const Box extent = bounding_box(s);
  const double dx = s.target.x - s.source.x;
  const double dy = s.target.y - s.source.y;
  const double x_per_y = dx / dy;  // one division per query; the rows' ranges are widened far beyond its rounding
  const int row_step = dy < 0 ? -1 : 1;
  const int column_step = dx < 0 ? -1 : 1;
  for (int row = row_step > 0 ? range.first_row : range.last_row; row >= range.first_row && row <= range.last_row;
       row += row_step) {
    int row_first_column = range.first_column;
    int row_last_column = range.last_column;
    if (range.first_row != range.last_row) {
      // The x-range of the segment within this row's y-slab. The end rows reach to the
      // segment's ends, so the parts beyond the domain (filed in edge rows) are covered.
      const double slab_low = row == range.first_row ? extent.min.y : domain_.min.y + row * cell_size_;
      const double slab_high = row == range.last_row ? extent.max.y : domain_.min.y + (row + 1) * cell_size_;
      const double x_at_low = s.source.x + (slab_low - s.source.y) * x_per_y;
      const double x_at_high = s.source.x + (slab_high - s.source.y) * x_per_y;
      if (std::isfinite(x_at_low) && std::isfinite(x_at_high)) {
        row_first_column = std::max(range.first_column, column_of(std::min(x_at_low, x_at_high)) - 1);
        row_last_column = std::min(range.last_column, column_of(std::max(x_at_low, x_at_high)) + 1);
      }
    }
    const bool last_row_walked = row == (row_step > 0 ? range.last_row : range.first_row);
    if (visit_row(RowWalk{row, row_first_column, row_last_column, column_step, last_row_walked})) return true;
  }
  return false;
}

}  // namespace replan::geometry
