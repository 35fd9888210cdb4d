#include "geometry/collision/static_obstacle_index.h"

#include <stdexcept>

#include "geometry/exact/exact_segment_box.h"
#include "geometry/exact/segment_box.h"

namespace replan::geometry {

namespace {

// Far above the rounding error of entry parameters in [0, 1].
constexpr double entry_order_tolerance = 1e-9;

int cells_along(double length, double cell_size) {
  return std::max(1, static_cast<int>(std::ceil(length / cell_size)));
}

}  // namespace

StaticObstacleIndex::StaticObstacleIndex(const Box& domain, double cell_size)
    : domain_(domain),
      cell_size_(cell_size),
      inverse_cell_size_(1.0 / cell_size),
      columns_(cells_along(domain.width(), cell_size)),
      rows_(cells_along(domain.height(), cell_size)),
      cells_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_)) {
  if (!(cell_size > 0) || !std::isfinite(cell_size)) {
    throw std::invalid_argument("StaticObstacleIndex: the cell size must be positive and finite");
  }
  if (!(domain.min.x <= domain.max.x && domain.min.y <= domain.max.y)) {
    throw std::invalid_argument("StaticObstacleIndex: the domain is not a box");
  }
}

void StaticObstacleIndex::insert(ObstacleId id, const Box& box) {
  boxes_.push_back({box, id});
  for (int row = row_of(box.min.y); row <= row_of(box.max.y); ++row) {
    for (int column = column_of(box.min.x); column <= column_of(box.max.x); ++column) {
      cells_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column)]
          .push_back({box, id});
    }
  }
}

bool StaticObstacleIndex::is_free(Point p) const {
  const auto& candidates = cell(column_of(p.x), row_of(p.y));
  return std::none_of(candidates.begin(), candidates.end(),
                      [p](const IndexedBox& candidate) { return contains(candidate.box, p); });
}

bool StaticObstacleIndex::is_free(const Segment& s) const {
  return !visit_candidates(s, [&](const IndexedBox& candidate) { return exact::segment_meets_box(s, candidate.box); });
}

std::optional<Contact> StaticObstacleIndex::first_contact(const Segment& s) const {
  const Box extent = bounding_box(s);
  std::optional<Contact> first;
  walk_candidates(
      s,
      [&](const IndexedBox& candidate) {
        if (!overlaps(extent, candidate.box)) return false;
        // Ordering only: a box whose rounded entry is clearly after the best one so far cannot
        // be first, whatever its exact answer; the exact test still certifies every hit kept.
        const double t = entry_parameter(s, candidate.box);
        if (first && t > first->parameter + entry_order_tolerance) return false;
        if (!exact::segment_meets_box(s, candidate.box)) return false;
        keep_first(first, {candidate.id, t, point_at(s, t)});
        return false;
      },
      [&](double unvisited_entry_bound) {
        return first && first->parameter + entry_order_tolerance < unvisited_entry_bound;
      });
  return first;
}

}  // namespace replan::geometry
