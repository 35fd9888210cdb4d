#include "geometry/collision/static_obstacle_index.h"

#include <algorithm>

#include "geometry/exact/exact_segment_box.h"
#include "geometry/exact/segment_box.h"

namespace replan::geometry {

StaticObstacleIndex::StaticObstacleIndex(const Box& domain, double cell_size)
    : grid_(domain, cell_size), cells_(grid_.cell_count()) {}

void StaticObstacleIndex::insert(ObstacleId id, const Box& box) {
  boxes_.push_back({box, id});
  grid_.for_each_cell(grid_.cells_of(box), [&](std::size_t cell) { cells_[cell].push_back({box, id}); });
}

bool StaticObstacleIndex::is_free(Point p, CollisionWork& work) const {
  ++work.cells_walked;
  for (const IndexedBox& candidate : cells_[grid_.cell_index(p)]) {
    ++work.static_rectangles_tested;
    if (contains(candidate.box, p)) return false;
  }
  return true;
}

bool StaticObstacleIndex::is_free(const Segment& s, CollisionWork& work) const {
  return !walk_counted(
      s, work, [&](const IndexedBox& candidate) { return exact::segment_meets_box(s, candidate.box); },
      [](double) { return false; });
}

std::optional<Contact> StaticObstacleIndex::first_contact(const Segment& s, CollisionWork& work) const {
  const Box extent = bounding_box(s);
  std::optional<Contact> first;
  walk_counted(
      s, work,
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
