// A uniform grid over configuration-space boxes, answering point and segment queries.
// The grid (geometry/collision/uniform_grid.h) culls exactly; every candidate is then
// decided by the exact test of geometry/exact/exact_segment_box.h. Obstacles can be
// inserted at any time (revealed hidden obstacles) without a rebuild.
//
// Copies are O(1): they share the boxes and their filing until one of them inserts, which
// then copies them for itself first. A run copies the world's index for each of its
// checkers and inserts only into the robot's own.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "geometry/collision/collision_work.h"
#include "geometry/collision/uniform_grid.h"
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
  // Copies share the storage. Declared, they leave no implicit move: a move copies too, so
  // the index moved from stays whole.
  StaticObstacleIndex(const StaticObstacleIndex&) = default;
  StaticObstacleIndex& operator=(const StaticObstacleIndex&) = default;

  void insert(ObstacleId id, const Box& box);
  std::size_t size() const { return storage_->boxes.size(); }
  const std::vector<IndexedBox>& boxes() const { return storage_->boxes; }
  double cell_size() const { return grid_.cell_size(); }

  // The queries add the cells they read and the rectangles they test to `work`.
  bool is_free(Point p, CollisionWork& work) const;
  bool is_free(const Segment& s, CollisionWork& work) const;
  // The box met first going from the source: least entry parameter, ties to the least id.
  std::optional<Contact> first_contact(const Segment& s, CollisionWork& work) const;

  // Calls `visit(const IndexedBox&)` for every box filed in a cell that `region` overlaps,
  // a box possibly more than once: among them every box that meets `region`.
  template <class Visitor>
  void visit_overlapping(const Box& region, Visitor&& visit) const;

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
  // The boxes filed in one row's cells: `entries` cell by cell from the least column, and
  // within a cell in the order inserted; a cell's boxes start at `column_starts[column]`
  // and end where the next cell's start, so any run of a row's cells is one array run.
  // `reaches[i]` tells which neighbouring cells also hold `entries[i]`'s box, so a walk
  // can skip a box it has already decided in the cell it came from.
  struct Row {
    std::vector<IndexedBox> entries;
    std::vector<std::uint8_t> reaches;         // Reach bits, one an entry
    std::vector<std::uint32_t> column_starts;  // one a column, and the end
    // Each cell's entries again, as indices into `entries` laid out as `entries` is: by
    // least y rising and by greatest y falling, so a search for the first box met going
    // down (or up) a cell can stop at the first box that starts too far on.
    std::vector<std::uint32_t> by_min_y, by_max_y_falling;
  };
  struct Storage {
    std::vector<IndexedBox> boxes;
    std::vector<Row> rows;
  };
  enum Reach : std::uint8_t { lesser_column = 1, greater_column = 2, lesser_row = 4, greater_row = 8 };

  // Offers the row's boxes to `meets(const Box&)` in the order walk() visits them, until
  // one meets the segment; adds the cells and boxes walk() would have visited up to it.
  // Returns the index in the row's entries of the box met, or no_hit.
  static constexpr std::uint32_t no_hit = UINT32_MAX;
  template <class Meets>
  std::uint32_t row_hit(const RowWalk& walk, Meets&& meets, std::uint64_t& cells, std::uint64_t& tested) const;

  // The storage to insert into, copied first if another index shares it.
  Storage& unshared_storage();

  UniformGrid grid_;
  std::shared_ptr<Storage> storage_;  // never null; shared storage is never written
  // storage_->rows.data(), so that a query reaches a row in one load as through a vector:
  // the row count is fixed, so the rows never move while storage_ holds them.
  const Row* rows_;
};

template <class Visitor>
void StaticObstacleIndex::visit_overlapping(const Box& region, Visitor&& visit) const {
  // A box is filed under every cell of its extent, by the same monotone mapping.
  const CellRange range = grid_.cells_of(region);
  for (int r = range.first_row; r <= range.last_row; ++r) {
    const Row& row = rows_[static_cast<std::size_t>(r)];
    const std::uint32_t end = row.column_starts[static_cast<std::size_t>(range.last_column) + 1];
    for (std::uint32_t i = row.column_starts[static_cast<std::size_t>(range.first_column)]; i < end; ++i) {
      visit(row.entries[i]);
    }
  }
}

template <class Visitor, class CellDone>
bool StaticObstacleIndex::walk_candidates(const Segment& s, Visitor&& visit, CellDone&& cell_done) const {
  return grid_.walk_rows(s, [&](const RowWalk& walk) {
    const Row& row = rows_[static_cast<std::size_t>(walk.row)];
    for (int column = walk.column_step > 0 ? walk.first_column : walk.last_column;
         column >= walk.first_column && column <= walk.last_column; column += walk.column_step) {
      const auto c = static_cast<std::size_t>(column);
      for (std::uint32_t i = row.column_starts[c]; i < row.column_starts[c + 1]; ++i) {
        if (visit(row.entries[i])) return true;
      }
      if (cell_done(grid_.bound_after(s, walk, column))) return true;
    }
    return false;
  });
}

template <class Meets>
std::uint32_t StaticObstacleIndex::row_hit(const RowWalk& walk, Meets&& meets, std::uint64_t& cells,
                                           std::uint64_t& tested) const {
  const Row& row = rows_[static_cast<std::size_t>(walk.row)];
  const IndexedBox* entries = row.entries.data();
  const std::uint32_t* starts = row.column_starts.data();
  const auto first = static_cast<std::size_t>(walk.first_column);
  const auto last = static_cast<std::size_t>(walk.last_column);
  const std::uint32_t begin = starts[first];
  const std::uint32_t end = starts[last + 1];
  if (walk.column_step > 0) {
    // Walk order is array order: one loop over the run.
    for (std::uint32_t i = begin; i < end; ++i) {
      if (!meets(entries[i].box)) continue;
      std::size_t column = first;
      while (starts[column + 1] <= i) ++column;
      cells += column - first + 1;
      tested += i - begin + 1;
      return i;
    }
  } else {
    for (std::size_t column = last + 1; column-- > first;) {
      for (std::uint32_t i = starts[column]; i < starts[column + 1]; ++i) {
        if (!meets(entries[i].box)) continue;
        cells += last - column + 1;
        tested += (end - starts[column + 1]) + (i - starts[column] + 1);
        return i;
      }
    }
  }
  cells += last - first + 1;
  tested += end - begin;
  return no_hit;
}

}  // namespace replan::geometry
