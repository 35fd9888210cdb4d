#include "planners/core/pending_changes.h"

#include <algorithm>
#include <cmath>

#include "geometry/exact/box_ops.h"

namespace replan::planners {
namespace {

geometry::Box cover(const geometry::Box& a, const geometry::Box& b) {
  return {{std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y)},
          {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y)}};
}

}  // namespace

geometry::Box ChangedRegion::extent() const { return vacated ? cover(*vacated, occupied) : occupied; }

geometry::Point ChangedRegion::centre() const {
  const geometry::Box box = extent();
  return {box.min.x + box.width() / 2, box.min.y + box.height() / 2};
}

double ChangedRegion::reach(double max_edge_length) const {
  const geometry::Box box = extent();
  // A relative margin far above the rounding of the centre, of hypot and of the index's
  // squared distances, so no end is left outside.
  return (std::hypot(box.width(), box.height()) / 2 + max_edge_length) * (1 + 1e-9);
}

void PendingChanges::add(const WorldChanges& changes, double robot_half_size) {
  for (const geometry::Obstacle& obstacle : changes.appeared) {
    add_region({obstacle.id, std::nullopt, geometry::inflate(obstacle.box, robot_half_size)});
  }
  for (const MovedObstacle& moved : changes.moved) {
    add_region(
        {moved.id, geometry::inflate(moved.before, robot_half_size), geometry::inflate(moved.after, robot_half_size)});
  }
}

void PendingChanges::add_region(const ChangedRegion& region) {
  const auto waiting =
      std::find_if(waiting_.begin(), waiting_.end(), [&](const ChangedRegion& other) { return other.id == region.id; });
  if (waiting == waiting_.end()) {
    waiting_.push_back(region);
    return;
  }
  // Every place the obstacle has left since its region was queued may free an edge.
  geometry::Box vacated = waiting->vacated ? cover(*waiting->vacated, waiting->occupied) : waiting->occupied;
  if (region.vacated) vacated = cover(vacated, *region.vacated);
  waiting->vacated = vacated;
  waiting->occupied = region.occupied;
}

ChangedRegion PendingChanges::take() {
  ChangedRegion region = waiting_.front();
  waiting_.pop_front();
  return region;
}

}  // namespace replan::planners
