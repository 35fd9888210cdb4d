// ERRT's waypoint cache (Bruce & Veloso 2002): a fixed-size array of states from earlier
// plans, filled with random replacement, from which new searches draw targets.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "geometry/base/random.h"
#include "geometry/exact/primitives.h"

namespace replan::planners {

class WaypointCache {
 public:
  explicit WaypointCache(std::size_t capacity) : capacity_(capacity) {}

  // Every waypoint of a plan goes in: appended while there is room, else over a random one.
  void add_plan(const std::vector<geometry::Point>& waypoints, Random& random);
  // A uniformly chosen waypoint; nullopt while the cache is empty.
  std::optional<geometry::Point> sample(Random& random) const;
  std::size_t size() const { return waypoints_.size(); }
  std::size_t capacity() const { return capacity_; }
  const std::vector<geometry::Point>& waypoints() const { return waypoints_; }

 private:
  std::size_t capacity_;
  std::vector<geometry::Point> waypoints_;
};

}  // namespace replan::planners
