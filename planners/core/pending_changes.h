// The places where the known world changed that a repairing planner (RRTX, RT-RRT*) has yet
// to look at: each an obstacle's vacated and occupied boxes, inflated by the robot's
// half-size as the known world inflates them. A repair may take several ticks when the
// budget runs out, so changes wait here in arrival order; a moving obstacle that moves
// again before its region is taken has the new move merged into its waiting region, so at
// most one region per obstacle waits.
#pragma once

#include <deque>
#include <optional>

#include "geometry/exact/primitives.h"
#include "planners/core/world_changes.h"

namespace replan::planners {

struct ChangedRegion {
  geometry::ObstacleId id = 0;
  // Where edges blocked before may have come free: a moving obstacle's earlier places.
  std::optional<geometry::Box> vacated;
  // Where free edges may have become blocked: where the obstacle is now.
  geometry::Box occupied;
  // The box covering both.
  geometry::Box extent() const;
  // Both ends of every edge of at most `max_edge_length` that meets the extent lie within
  // this distance of the extent's centre (its half-diagonal plus that length), so one
  // radius look-up finds every edge a repair must look at.
  double reach(double max_edge_length) const;
  geometry::Point centre() const;
};

class PendingChanges {
 public:
  void add(const WorldChanges& changes, double robot_half_size);
  bool empty() const { return waiting_.empty(); }
  std::size_t size() const { return waiting_.size(); }
  // The oldest region, removed from the queue.
  ChangedRegion take();

 private:
  void add_region(const ChangedRegion& region);

  std::deque<ChangedRegion> waiting_;
};

}  // namespace replan::planners
