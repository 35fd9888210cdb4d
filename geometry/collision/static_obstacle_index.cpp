#include "geometry/collision/static_obstacle_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/exact/exact_segment_box.h"
#include "geometry/exact/segment_box.h"

namespace replan::geometry {

namespace {

// Which boxes may still be met first: on each axis with d != 0, entry_parameter's entry
// is at least fl(a / d) for a = fl(near side - source) (its sign flipped when d < 0,
// which is exact), and at most 1. Without a division:
// - entry_parameter(box) > T (so keep_first would not keep the box) once a > next_up(T) |d|
//   on some axis, for T < 1. With U = T + 2^-30 > next_up(T) and m = fl(U |d|), the
//   threshold m (1 + 2^-52) is at least an ulp above m, so above the exact U |d|.
// - a * fl(1 / d) is within 2^-51 of fl(a / d) relatively (two roundings of 2^-53 and the
//   quotient's own), far inside the margin of at_most(); a met box's entry_parameter is the
//   largest of these over the axes, and 0, clipped to 1.
// Deltas outside [2^-900, 2^900] give no threshold, and any product that is not finite no bound.
class EntryBounds {
 public:
  explicit EntryBounds(const Segment& s)
      : source_(s.source), dx_(s.target.x - s.source.x), dy_(s.target.y - s.source.y) {}

  // From now on, cannot_come_first() tells boxes that enter after `parameter`.
  void exclude_after(double parameter) {
    x_threshold_ = threshold(parameter, dx_);
    y_threshold_ = threshold(parameter, dy_);
  }
  bool later_on_y(const Box& b) const { return y_ahead(b) > y_threshold_; }
  bool cannot_come_first(const Box& b) const {
    const bool later_on_x = x_ahead(b) > x_threshold_;
    const bool later_on_y = y_ahead(b) > y_threshold_;
    return later_on_x | later_on_y;
  }

 private:
  static constexpr double no_threshold = std::numeric_limits<double>::infinity();
  static bool usable(double delta) { return std::abs(delta) >= 0x1p-900 && std::abs(delta) <= 0x1p900; }
  static double threshold(double parameter, double delta) {
    if (!(parameter < 1) || !usable(delta)) return no_threshold;
    const double m = (parameter + 0x1p-30) * std::abs(delta);
    return m + m * 0x1p-52;
  }
  double x_ahead(const Box& b) const { return dx_ > 0 ? b.min.x - source_.x : source_.x - b.max.x; }
  double y_ahead(const Box& b) const { return dy_ > 0 ? b.min.y - source_.y : source_.y - b.max.y; }

  Point source_;
  double dx_, dy_;
  double x_threshold_ = no_threshold;
  double y_threshold_ = no_threshold;
};

// Files the entry just inserted at `position` (the end of the cell starting at
// `cell_begin`) into `order`, the cells' entries as indices sorted by `before` within each cell.
template <class Before>
void file_in_order(std::vector<std::uint32_t>& order, const std::vector<IndexedBox>& entries, std::uint32_t cell_begin,
                   std::uint32_t position, Before before) {
  for (std::uint32_t& index : order) index += index >= position ? 1 : 0;
  const auto cell = order.begin() + cell_begin;
  const auto at = std::upper_bound(cell, order.begin() + position, position, [&](std::uint32_t a, std::uint32_t b) {
    return before(entries[a].box, entries[b].box);
  });
  order.insert(at, position);
}

}  // namespace

StaticObstacleIndex::StaticObstacleIndex(const Box& domain, double cell_size)
    : grid_(domain, cell_size),
      storage_(std::make_shared<Storage>(Storage{
          {},
          std::vector<Row>(
              static_cast<std::size_t>(grid_.rows()),
              Row{{}, {}, std::vector<std::uint32_t>(static_cast<std::size_t>(grid_.columns()) + 1, 0), {}, {}})})),
      rows_(storage_->rows.data()) {}

StaticObstacleIndex::Storage& StaticObstacleIndex::unshared_storage() {
  if (storage_.use_count() > 1) {
    storage_ = std::make_shared<Storage>(*storage_);
    rows_ = storage_->rows.data();
  }
  return *storage_;
}

void StaticObstacleIndex::insert(ObstacleId id, const Box& box) {
  Storage& storage = unshared_storage();
  storage.boxes.push_back({box, id});
  const CellRange range = grid_.cells_of(box);
  for (int r = range.first_row; r <= range.last_row; ++r) {
    Row& row = storage.rows[static_cast<std::size_t>(r)];
    for (int column = range.first_column; column <= range.last_column; ++column) {
      // Last in its cell: the later cells' runs shift up by one.
      const auto cell_end = row.column_starts.begin() + column + 1;
      row.entries.insert(row.entries.begin() + *cell_end, {box, id});
      const int reach = (column > range.first_column ? lesser_column : 0) |
                        (column < range.last_column ? greater_column : 0) | (r > range.first_row ? lesser_row : 0) |
                        (r < range.last_row ? greater_row : 0);
      row.reaches.insert(row.reaches.begin() + *cell_end, static_cast<std::uint8_t>(reach));
      file_in_order(row.by_min_y, row.entries, *(cell_end - 1), *cell_end,
                    [](const Box& a, const Box& b) { return a.min.y < b.min.y; });
      file_in_order(row.by_max_y_falling, row.entries, *(cell_end - 1), *cell_end,
                    [](const Box& a, const Box& b) { return a.max.y > b.max.y; });
      for (auto start = cell_end; start != row.column_starts.end(); ++start) ++*start;
    }
  }
}

bool StaticObstacleIndex::is_free(Point p, CollisionWork& work) const {
  ++work.cells_walked;
  const CellRange cell = grid_.cells_of({p, p});
  const Row& row = rows_[static_cast<std::size_t>(cell.first_row)];
  const auto column = static_cast<std::size_t>(cell.first_column);
  for (std::uint32_t i = row.column_starts[column]; i < row.column_starts[column + 1]; ++i) {
    ++work.static_rectangles_tested;
    if (contains(row.entries[i].box, p)) return false;
  }
  return true;
}

bool StaticObstacleIndex::is_free(const Segment& s, CollisionWork& work) const {
  std::uint64_t cells = 0;
  std::uint64_t tested = 0;
  const exact::SegmentBoxTest meets(s);
  const bool blocked =
      grid_.walk_rows(s, [&](const RowWalk& walk) { return row_hit(walk, meets, cells, tested) != no_hit; });
  work.cells_walked += cells;
  work.static_rectangles_tested += tested;
  return !blocked;
}

std::optional<Contact> StaticObstacleIndex::first_contact(const Segment& s, CollisionWork& work) const {
  std::uint64_t cells = 0;
  std::uint64_t tested = 0;
  const exact::SegmentBoxTest meets(s);
  EntryBounds entry_bounds(s);
  std::optional<Contact> first;
  // A box filed in the cell walked just before this one in its row, or in this column of
  // the row walked before, has been decided already: met and kept, or not first.
  const int row_step = s.target.y < s.source.y ? -1 : 1;
  const bool going_down = s.target.y > s.source.y;
  const std::uint8_t from_previous_column_bit = s.target.x < s.source.x ? greater_column : lesser_column;
  const std::uint8_t from_previous_row_bit = row_step < 0 ? greater_row : lesser_row;
  bool previous_row_walked = false;
  int previous_first_column = 0;
  int previous_last_column = -1;
  grid_.walk_rows(s, [&](const RowWalk& walk) {
    // Until a box is met no cell can end the walk, so a row without one is a plain scan.
    const Row& row = rows_[static_cast<std::size_t>(walk.row)];
    const int start_column = walk.column_step > 0 ? walk.first_column : walk.last_column;
    int column = start_column;
    // The row's first hit when the scan below finds it; the boxes before it in its cell meet nothing.
    std::uint32_t hit = no_hit;
    const bool row_above_walked = previous_row_walked;
    const int above_first = previous_first_column;
    const int above_last = previous_last_column;
    previous_row_walked = true;
    previous_first_column = walk.first_column;
    previous_last_column = walk.last_column;
    if (!first) {
      std::uint64_t row_cells = 0;
      std::uint64_t row_tested = 0;
      hit = row_hit(walk, meets, row_cells, row_tested);
      if (hit == no_hit) {
        cells += row_cells;
        tested += row_tested;
        return false;
      }
      // The cells before the one holding the hit meet nothing: counted, not searched again.
      const int skipped = static_cast<int>(row_cells) - 1;
      const int hit_column = column + walk.column_step * skipped;
      const auto low = static_cast<std::size_t>(std::min(column, hit_column - walk.column_step));
      cells += static_cast<std::uint64_t>(skipped);
      if (skipped > 0) tested += row.column_starts[low + static_cast<std::size_t>(skipped)] - row.column_starts[low];
      column = hit_column;
    }
    // Cell by cell from here: the walk ends after the first cell beyond which nothing
    // unvisited can enter before the best box so far.
    for (; column >= walk.first_column && column <= walk.last_column; column += walk.column_step) {
      const auto c = static_cast<std::size_t>(column);
      const std::uint32_t end = row.column_starts[c + 1];
      ++cells;
      tested += end - row.column_starts[c];
      // In the cell of a row's first hit, the boxes before the hit meet nothing.
      const std::uint32_t known_free_before = hit == no_hit ? 0 : hit;
      hit = no_hit;
      const std::uint8_t decided_bits =
          (column != start_column ? from_previous_column_bit : 0) |
          (row_above_walked && above_first <= column && column <= above_last ? from_previous_row_bit : 0);
      // In the order of the boxes' near sides: past the first that starts too far on, none can come first.
      const std::uint32_t* order = going_down ? row.by_min_y.data() : row.by_max_y_falling.data();
      for (std::uint32_t j = row.column_starts[c]; j < end; ++j) {
        const std::uint32_t i = order[j];
        if (i < known_free_before || (row.reaches[i] & decided_bits)) continue;
        const IndexedBox& candidate = row.entries[i];
        if (entry_bounds.later_on_y(candidate.box)) break;
        if (entry_bounds.cannot_come_first(candidate.box) || !meets(candidate.box)) continue;
        const double t = entry_parameter(s, candidate.box);
        keep_first(first, {candidate.id, t, point_at(s, t)});
        entry_bounds.exclude_after(first->parameter);
      }
      if (first && first->parameter + entry_order_tolerance < grid_.bound_after(s, walk, column)) return true;
    }
    return false;
  });
  work.cells_walked += cells;
  work.static_rectangles_tested += tested;
  return first;
}

}  // namespace replan::geometry
