#include "geometry/nearest/bucket_grid_nearest.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace replan::geometry {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

double squared(double value) { return value * value; }

bool inside(const Box& box, Point point) {
  return box.min.x <= point.x && point.x <= box.max.x && box.min.y <= point.y && point.y <= box.max.y;
}

// Bands of `width` from `origin`, open-ended at both ends; the interior bounds never
// decrease, which is all the search needs of them (two may round to the same value).
std::vector<double> band_bounds(double origin, double width, std::size_t bands) {
  std::vector<double> bounds(bands + 1);
  bounds.front() = -infinity;
  for (std::size_t band = 1; band < bands; ++band) bounds[band] = origin + static_cast<double>(band) * width;
  bounds.back() = infinity;
  return bounds;
}

}  // namespace

BucketGridNearest::BucketGridNearest(LookupCounter& counter) : NearestNeighbors(counter) { clear(); }

void BucketGridNearest::clear() {
  xs_.clear();
  ys_.clear();
  ids_.clear();
  next_in_cell_.clear();
  cell_of_slot_.clear();
  slot_by_id_.clear();
  columns_ = rows_ = 1;
  column_bounds_ = row_bounds_ = {-infinity, infinity};
  cell_heads_.assign(1, none);
  laid_out_size_ = 0;
  outside_since_layout_ = 0;
}

void BucketGridNearest::insert(std::size_t id, Point point) {
  if (id < slot_by_id_.size() && slot_by_id_[id] != none) {
    throw std::invalid_argument("BucketGridNearest::insert: id already present");
  }
  if (size() >= none - 1) throw std::length_error("BucketGridNearest::insert: too many points");
  if (id >= slot_by_id_.size()) slot_by_id_.resize(std::max(id + 1, 2 * slot_by_id_.size()), none);
  const std::size_t slot = size();
  slot_by_id_[id] = static_cast<std::uint32_t>(slot);
  xs_.push_back(point.x);
  ys_.push_back(point.y);
  ids_.push_back(id);
  next_in_cell_.push_back(none);
  cell_of_slot_.push_back(static_cast<std::uint32_t>(cell_of(point)));
  link(slot);
  if (laid_out_size_ > 0 && !inside(laid_out_box_, point)) ++outside_since_layout_;
  if (size() >= first_layout_size && (size() >= 2 * laid_out_size_ || 2 * outside_since_layout_ > laid_out_size_)) {
    lay_out();
  }
}

void BucketGridNearest::remove(std::size_t id) {
  if (id >= slot_by_id_.size() || slot_by_id_[id] == none) {
    throw std::invalid_argument("BucketGridNearest::remove: id not present");
  }
  const std::size_t slot = slot_by_id_[id];
  slot_by_id_[id] = none;
  unlink(slot);
  const std::size_t last = size() - 1;
  if (slot != last) {
    unlink(last);
    xs_[slot] = xs_[last];
    ys_[slot] = ys_[last];
    ids_[slot] = ids_[last];
    cell_of_slot_[slot] = cell_of_slot_[last];
    slot_by_id_[ids_[slot]] = static_cast<std::uint32_t>(slot);
    link(slot);
  }
  xs_.pop_back();
  ys_.pop_back();
  ids_.pop_back();
  next_in_cell_.pop_back();
  cell_of_slot_.pop_back();
  // A grid laid out for many more points than remain would make queries visit empty cells.
  if (4 * size() < laid_out_size_) lay_out();
}

void BucketGridNearest::lay_out() {
  laid_out_size_ = size();
  outside_since_layout_ = 0;
  columns_ = rows_ = 1;
  if (size() > 0) {
    laid_out_box_ = {{xs_.front(), ys_.front()}, {xs_.front(), ys_.front()}};
    for (std::size_t slot = 0; slot < size(); ++slot) {
      laid_out_box_.min = {std::min(laid_out_box_.min.x, xs_[slot]), std::min(laid_out_box_.min.y, ys_[slot])};
      laid_out_box_.max = {std::max(laid_out_box_.max.x, xs_[slot]), std::max(laid_out_box_.max.y, ys_[slot])};
    }
    const double cells = std::max(1.0, static_cast<double>(size()) / target_load);
    const double width = laid_out_box_.width(), height = laid_out_box_.height();
    // Square cells; for a flat box, at most `cells` along its long side.
    cell_width_ = std::max(std::sqrt(width * height / cells), std::max(width, height) / cells);
    if (size() >= first_layout_size && cell_width_ > 0 && std::isfinite(cell_width_)) {
      columns_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(width / cell_width_)));
      rows_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(height / cell_width_)));
    }
    origin_x_ = laid_out_box_.min.x;
    origin_y_ = laid_out_box_.min.y;
  }
  column_bounds_ = band_bounds(origin_x_, cell_width_, columns_);
  row_bounds_ = band_bounds(origin_y_, cell_width_, rows_);
  cell_heads_.assign(columns_ * rows_, none);
  for (std::size_t slot = 0; slot < size(); ++slot) {
    cell_of_slot_[slot] = static_cast<std::uint32_t>(cell_of({xs_[slot], ys_[slot]}));
    link(slot);
  }
}

// An estimate from the arithmetic, then corrected against the stored bounds, which decide.
std::size_t BucketGridNearest::band_of(double coordinate, const std::vector<double>& bounds, double origin,
                                       double width) {
  const std::size_t bands = bounds.size() - 1;
  const double estimate = std::floor((coordinate - origin) / width);
  std::size_t band = estimate >= static_cast<double>(bands) ? bands - 1
                     : estimate > 0                         ? static_cast<std::size_t>(estimate)
                                                            : 0;
  while (band > 0 && coordinate < bounds[band]) --band;
  while (band + 1 < bands && coordinate >= bounds[band + 1]) ++band;
  return band;
}

std::size_t BucketGridNearest::cell_of(Point point) const {
  return band_of(point.y, row_bounds_, origin_y_, cell_width_) * columns_ +
         band_of(point.x, column_bounds_, origin_x_, cell_width_);
}

void BucketGridNearest::link(std::size_t slot) {
  std::uint32_t& head = cell_heads_[cell_of_slot_[slot]];
  next_in_cell_[slot] = head;
  head = static_cast<std::uint32_t>(slot);
}

void BucketGridNearest::unlink(std::size_t slot) {
  std::uint32_t* link = &cell_heads_[cell_of_slot_[slot]];
  while (*link != slot) link = &next_in_cell_[*link];
  *link = next_in_cell_[slot];
}

// Points of a lower band lie below its upper bound, which lies at or below the query;
// points of a higher band at or above its lower bound, at or above the query. Rounding
// is monotone, so a point's computed offset from the query is at least this computed gap.
double BucketGridNearest::gap(double query, const std::vector<double>& bounds, std::size_t band,
                              std::size_t query_band) {
  if (band < query_band) return query - bounds[band + 1];
  if (band > query_band) return bounds[band] - query;
  return 0;
}

void BucketGridNearest::scan_nearest_cell(std::size_t column, std::size_t row, double gap_x, double gap_y, Point query,
                                          NearestCandidate& best, std::uint64_t& visited) const {
  if (squared(gap_x) + squared(gap_y) > best.squared_distance) return;
  for (std::uint32_t slot = cell_heads_[row * columns_ + column]; slot != none; slot = next_in_cell_[slot]) {
    ++visited;
    const double dx = xs_[slot] - query.x;
    const double dy = ys_[slot] - query.y;
    best.offer(dx * dx + dy * dy, ids_[slot]);
  }
}

// A window of cells grows around the query's cell, one band at a time, always on the
// side whose next band is nearest, so it grows like a disc and the cells nearest the
// query tighten the bound first (a query far outside the points' box then visits a strip,
// not every band across). It stops once the nearest next band's gap exceeds the best
// distance: every band beyond is farther still, and the best only shrinks.
std::optional<std::size_t> BucketGridNearest::find_nearest(Point query) const {
  if (empty()) return std::nullopt;
  const std::size_t query_column = band_of(query.x, column_bounds_, origin_x_, cell_width_);
  const std::size_t query_row = band_of(query.y, row_bounds_, origin_y_, cell_width_);
  NearestCandidate best;
  std::size_t column_min = query_column, column_max = query_column, row_min = query_row, row_max = query_row;
  std::uint64_t& visited = counter().points_visited;
  scan_nearest_cell(query_column, query_row, 0, 0, query, best, visited);
  const auto column_gap = [&](std::size_t column) { return gap(query.x, column_bounds_, column, query_column); };
  const auto row_gap = [&](std::size_t row) { return gap(query.y, row_bounds_, row, query_row); };
  while (true) {
    // The gaps to the four sides' next bands; a side at the grid's edge has none.
    const std::array<bool, 4> exists{column_min > 0, column_max + 1 < columns_, row_min > 0, row_max + 1 < rows_};
    const std::array<double, 4> gaps{exists[0] ? column_gap(column_min - 1) : 0,
                                     exists[1] ? column_gap(column_max + 1) : 0, exists[2] ? row_gap(row_min - 1) : 0,
                                     exists[3] ? row_gap(row_max + 1) : 0};
    std::size_t side = 4;
    for (std::size_t candidate = 0; candidate < 4; ++candidate) {
      if (exists[candidate] && (side == 4 || gaps[candidate] < gaps[side])) side = candidate;
    }
    if (side == 4 || squared(gaps[side]) > best.squared_distance) break;
    if (side < 2) {
      const std::size_t column = side == 0 ? --column_min : ++column_max;
      for (std::size_t row = row_min; row <= row_max; ++row) {
        scan_nearest_cell(column, row, gaps[side], row_gap(row), query, best, visited);
      }
    } else {
      const std::size_t row = side == 2 ? --row_min : ++row_max;
      for (std::size_t column = column_min; column <= column_max; ++column) {
        scan_nearest_cell(column, row, column_gap(column), gaps[side], query, best, visited);
      }
    }
  }
  return best.id;
}

void BucketGridNearest::find_within_radius(Point query, double radius, std::vector<std::size_t>& out) const {
  const double squared_radius = radius * radius;
  const std::size_t query_column = band_of(query.x, column_bounds_, origin_x_, cell_width_);
  const std::size_t query_row = band_of(query.y, row_bounds_, origin_y_, cell_width_);
  const auto column_gap = [&](std::size_t column) { return gap(query.x, column_bounds_, column, query_column); };
  const auto row_gap = [&](std::size_t row) { return gap(query.y, row_bounds_, row, query_row); };
  std::size_t column_min = query_column, column_max = query_column, row_min = query_row, row_max = query_row;
  while (column_min > 0 && squared(column_gap(column_min - 1)) <= squared_radius) --column_min;
  while (column_max + 1 < columns_ && squared(column_gap(column_max + 1)) <= squared_radius) ++column_max;
  while (row_min > 0 && squared(row_gap(row_min - 1)) <= squared_radius) --row_min;
  while (row_max + 1 < rows_ && squared(row_gap(row_max + 1)) <= squared_radius) ++row_max;
  for (std::size_t row = row_min; row <= row_max; ++row) {
    const double gap_y = row_gap(row);
    for (std::size_t column = column_min; column <= column_max; ++column) {
      if (squared(column_gap(column)) + squared(gap_y) > squared_radius) continue;
      for (std::uint32_t slot = cell_heads_[row * columns_ + column]; slot != none; slot = next_in_cell_[slot]) {
        ++counter().points_visited;
        const double dx = xs_[slot] - query.x;
        const double dy = ys_[slot] - query.y;
        if (dx * dx + dy * dy <= squared_radius) out.push_back(ids_[slot]);
      }
    }
  }
}

}  // namespace replan::geometry
