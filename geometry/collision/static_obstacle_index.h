// A uniform grid over configuration-space boxes, answering point and segment queries.
//
// Culling is exact: a box is filed under every cell its extent maps to, a query visits
// every cell its extent (per row, for a segment) maps to, and both use the same monotone
// double mapping, so a box that truly meets a query always shares a visited cell with it.
// The row walk widens each row's range by one cell, far more than its rounding error.
// Every candidate is then decided by the exact test of geometry/exact_segment_box.h.
// Obstacles can be inserted at any time (revealed hidden obstacles) without a rebuild.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "geometry/exact/box_ops.h"
#include "geometry/exact/contact.h"

namespace replan::geometry {

struct IndexedBox {
  Box box;
  ObstacleId id;
};

class StaticObstacleIndex {
 public:
  // `domain` is the region the grid spans; anything beyond it is filed in the edge cells,
  // which stays correct, only slower.
  StaticObstacleIndex(const Box& domain, double cell_size);

  void insert(ObstacleId id, const Box& box);
  std::size_t size() const { return boxes_.size(); }
  const std::vector<IndexedBox>& boxes() const { return boxes_; }

  bool is_free(Point p) const;
  bool is_free(const Segment& s) const;
  // The box met first going from the source: least entry parameter, ties to the least id.
  std::optional<Contact> first_contact(const Segment& s) const;

  // Calls `visit(const IndexedBox&)` for every box filed in a cell the segment may cross,
  // a box possibly more than once, until `visit` returns true. Returns whether it stopped.
  template <class Visitor>
  bool visit_candidates(const Segment& s, Visitor&& visit) const {
    return walk_candidates(s, visit, [](double) { return false; });
  }

  // As visit_candidates, and after each cell calls `cell_done(bound)`, where `bound` is a
  // lower bound on the entry parameter of every box the segment meets that has not been
  // visited yet (with a margin of half a cell, far above rounding); `cell_done` returning
  // true stops the walk too. It lets a search for the nearest box stop early.
  template <class Visitor, class CellDone>
  bool walk_candidates(const Segment& s, Visitor&& visit, CellDone&& cell_done) const;

 private:
  int column_of(double x) const { return cell_of(x, domain_.min.x, columns_); }
  int row_of(double y) const { return cell_of(y, domain_.min.y, rows_); }
  int cell_of(double v, double origin, int count) const {
    const double cell = std::floor((v - origin) * inverse_cell_size_);
    if (!(cell > 0)) return 0;  // also catches NaN
    return cell >= count ? count - 1 : static_cast<int>(cell);
  }
  const std::vector<IndexedBox>& cell(int column, int row) const {
    return cells_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
                  static_cast<std::size_t>(column)];
  }

  Box domain_;
  double cell_size_;
  double inverse_cell_size_;
  int columns_;
  int rows_;
  std::vector<IndexedBox> boxes_;
  std::vector<std::vector<IndexedBox>> cells_;  // copies, so a scan reads one array
};

// A box the segment meets is filed in the cell of its entry point, and that cell is
// visited (the row and column mappings are monotone), so a box not yet visited enters
// beyond the cells walked so far. Cells are walked row by row from the source's side, and
// within a row column by column from the source's side: past the boundary at the middle
// of the current row (or column), whatever the rounding of the mapping.
template <class Visitor, class CellDone>
bool StaticObstacleIndex::walk_candidates(const Segment& s, Visitor&& visit, CellDone&& cell_done) const {
  const Box extent = bounding_box(s);
  const int first_row = row_of(extent.min.y);
  const int last_row = row_of(extent.max.y);
  const int first_column = column_of(extent.min.x);
  const int last_column = column_of(extent.max.x);
  const double dx = s.target.x - s.source.x;
  const double dy = s.target.y - s.source.y;
  const int row_step = dy < 0 ? -1 : 1;
  const int column_step = dx < 0 ? -1 : 1;
  constexpr double no_bound = std::numeric_limits<double>::infinity();
  const auto beyond_middle = [this](int cell, double origin, double from, double delta) {
    return (origin + (cell + 0.5) * cell_size_ - from) / delta;
  };
  for (int row = row_step > 0 ? first_row : last_row; row >= first_row && row <= last_row; row += row_step) {
    int row_first_column = first_column;
    int row_last_column = last_column;
    if (first_row != last_row) {
      // The x-range of the segment within this row's y-slab. The end rows reach to the
      // segment's ends, so the parts beyond the domain (filed in edge rows) are covered.
      const double slab_low = row == first_row ? extent.min.y : domain_.min.y + row * cell_size_;
      const double slab_high = row == last_row ? extent.max.y : domain_.min.y + (row + 1) * cell_size_;
      const double x_at_low = s.source.x + (slab_low - s.source.y) * dx / dy;
      const double x_at_high = s.source.x + (slab_high - s.source.y) * dx / dy;
      if (std::isfinite(x_at_low) && std::isfinite(x_at_high)) {
        row_first_column = std::max(first_column, column_of(std::min(x_at_low, x_at_high)) - 1);
        row_last_column = std::min(last_column, column_of(std::max(x_at_low, x_at_high)) + 1);
      }
    }
    const bool last_row_walked = row == (row_step > 0 ? last_row : first_row);
    const double later_rows_bound = last_row_walked ? no_bound : beyond_middle(row, domain_.min.y, s.source.y, dy);
    const int final_column = column_step > 0 ? row_last_column : row_first_column;
    for (int column = column_step > 0 ? row_first_column : row_last_column;
         column >= row_first_column && column <= row_last_column; column += column_step) {
      for (const IndexedBox& candidate : cell(column, row)) {
        if (visit(candidate)) return true;
      }
      const double later_columns_bound =
          column == final_column ? no_bound : beyond_middle(column, domain_.min.x, s.source.x, dx);
      if (cell_done(std::min(later_rows_bound, later_columns_bound))) return true;
    }
  }
  return false;
}

}  // namespace replan::geometry
