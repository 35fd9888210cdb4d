#include "planners/core/pending_changes.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace replan::geometry;
using namespace replan::planners;

TEST_CASE("pending changes merge an obstacle's moves until its region is taken", "[pending-changes]") {
  PendingChanges pending;
  WorldChanges first;
  first.appeared.push_back({3, Box{{10, 10}, {20, 20}}});
  first.moved.push_back({7, Box{{0, 0}, {10, 10}}, Box{{2, 0}, {12, 10}}});
  pending.add(first, 5);
  WorldChanges second;
  second.moved.push_back({7, Box{{2, 0}, {12, 10}}, Box{{4, 1}, {14, 11}}});
  pending.add(second, 5);
  REQUIRE(pending.size() == 2);

  // Inflated by the half-size 5 on every side.
  const ChangedRegion appeared = pending.take();
  CHECK(appeared.id == 3);
  CHECK(!appeared.vacated);
  CHECK(appeared.occupied == Box{{5, 5}, {25, 25}});

  // Both places it left, and where it is now.
  const ChangedRegion moved = pending.take();
  CHECK(moved.id == 7);
  REQUIRE(moved.vacated);
  CHECK(*moved.vacated == Box{{-5, -5}, {17, 15}});
  CHECK(moved.occupied == Box{{-1, -4}, {19, 16}});
  CHECK(moved.extent() == Box{{-5, -5}, {19, 16}});
  CHECK(moved.centre() == Point{7, 5.5});
  // Half the diagonal of 24 x 21, plus the edge length.
  CHECK(moved.reach(10) >= std::hypot(24.0, 21.0) / 2 + 10);
  CHECK(pending.empty());

  // A move after the region was taken waits as a region of its own.
  pending.add(second, 5);
  CHECK(pending.size() == 1);
}
