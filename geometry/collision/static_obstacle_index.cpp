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
  bool cannot_come_first(const Box& b) const {
    const bool later_on_x = x_ahead(b) > x_threshold_;
    const bool later_on_y = y_ahead(b) > y_threshold_;
    return later_on_x | later_on_y;
  }

  // At least entry_parameter(s, box) for a box the segment meets.
  double at_most(const Box& b) const {
    const double x_entry = dx_ == 0 ? 0 : x_ahead(b) * inverse_dx_;
    const double y_entry = dy_ == 0 ? 0 : y_ahead(b) * inverse_dy_;
    const double entry = std::max(x_entry, y_entry);
    if (!std::isfinite(entry) || !(usable(dx_) || dx_ == 0) || !(usable(dy_) || dy_ == 0)) return 1;
    return std::min(std::max(entry + std::abs(entry) * 0x1p-48 + 0x1p-1000, 0.0), 1.0);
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
  double inverse_dx_ = usable(dx_) ? 1 / std::abs(dx_) : 0;
  double inverse_dy_ = usable(dy_) ? 1 / std::abs(dy_) : 0;
  double x_threshold_ = no_threshold;
  double y_threshold_ = no_threshold;
};

}  // namespace

StaticObstacleIndex::StaticObstacleIndex(const Box& domain, double cell_size)
    : grid_(domain, cell_size),
      rows_(static_cast<std::size_t>(grid_.rows()),
            Row{{}, std::vector<std::uint32_t>(static_cast<std::size_t>(grid_.columns()) + 1, 0)}) {}

void StaticObstacleIndex::insert(ObstacleId id, const Box& box) {
  boxes_.push_back({box, id});
  const CellRange range = grid_.cells_of(box);
  for (int r = range.first_row; r <= range.last_row; ++r) {
    Row& row = rows_[static_cast<std::size_t>(r)];
    for (int column = range.first_column; column <= range.last_column; ++column) {
      // Last in its cell: the later cells' runs shift up by one.
      const auto cell_end = row.column_starts.begin() + column + 1;
      row.entries.insert(row.entries.begin() + *cell_end, {box, id});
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
  const bool blocked = grid_.walk_rows(s, [&](const RowWalk& walk) { return row_has_hit(walk, meets, cells, tested); });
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
  grid_.walk_rows(s, [&](const RowWalk& walk) {
    // Until a box is met no cell can end the walk, so a row without one is a plain scan.
    const Row& row = rows_[static_cast<std::size_t>(walk.row)];
    int column = walk.column_step > 0 ? walk.first_column : walk.last_column;
    if (!first) {
      std::uint64_t row_cells = 0;
      std::uint64_t row_tested = 0;
      if (!row_has_hit(walk, meets, row_cells, row_tested)) {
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
      const std::uint32_t begin = row.column_starts[c];
      const std::uint32_t end = row.column_starts[c + 1];
      ++cells;
      tested += end - begin;
      // First the least bound on the entry of the boxes met here, then the exact
      // parameter only of the boxes that may enter before it.
      for (std::uint32_t i = begin; !(first && first->parameter == 0) && i < end; ++i) {
        const Box& box = row.entries[i].box;
        if (entry_bounds.cannot_come_first(box) || !meets(box)) continue;
        const double bound = entry_bounds.at_most(box);
        entry_bounds.exclude_after(bound);
        if (bound <= 0x1p-999) break;  // no lower bound to find: within rounding of 0
      }
      for (std::uint32_t i = begin; i < end; ++i) {
        const IndexedBox& candidate = row.entries[i];
        // Nothing enters before 0 (a motion starting in boxes): only a lesser id can win.
        if (first && first->parameter == 0 && candidate.id >= first->obstacle) continue;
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
