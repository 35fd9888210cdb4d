#include "planners/core/waypoint_cache.h"

#include <catch2/catch.hpp>
#include <set>

using replan::Random;
using replan::geometry::Point;
using replan::planners::WaypointCache;

TEST_CASE("the waypoint cache fills, then replaces at random", "[errt]") {
  Random random(3);
  WaypointCache cache(4);
  CHECK_FALSE(cache.sample(random));
  cache.add_plan({{0, 0}, {1, 0}, {2, 0}}, random);
  CHECK(cache.size() == 3);
  cache.add_plan({{3, 0}, {4, 0}, {5, 0}}, random);
  CHECK(cache.size() == 4);
  // The last plan's final waypoint is always in: nothing can have replaced it.
  const auto& kept = cache.waypoints();
  CHECK(std::find(kept.begin(), kept.end(), Point{5, 0}) != kept.end());
  std::set<double> sampled;
  for (int i = 0; i < 200; ++i) sampled.insert(cache.sample(random)->x);
  CHECK(sampled.size() == 4);
}
