#include "planners/mprrt/changed_regions.h"

#include <algorithm>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "geometry/exact/box_ops.h"

using namespace replan::geometry;
using replan::planners::ChangedRegions;

namespace {

// Small integers, so that boxes often touch on a side or a corner (closed boxes meet there).
Box random_box(std::mt19937_64& random, int span, int largest_side) {
  std::uniform_int_distribution<int> corner(-span, span), side(0, largest_side);
  const double x = corner(random), y = corner(random);
  return {{x, y}, {x + side(random), y + side(random)}};
}

bool meets_any(const std::vector<Box>& regions, const Box& box) {
  return std::any_of(regions.begin(), regions.end(), [&box](const Box& region) { return overlaps(box, region); });
}

}  // namespace

TEST_CASE("changed regions answer as testing every region does", "[mprrt]") {
  std::mt19937_64 random(17);
  // Few regions and many; close together (one cell) and spread (the grid's side capped).
  for (const int span : {10, 300, 5000}) {
    for (const std::size_t count : {1, 7, 60}) {
      std::vector<Box> regions;
      for (std::size_t i = 0; i < count; ++i) regions.push_back(random_box(random, span, 40));
      const ChangedRegions grid(regions);
      INFO("span " << span << ", " << count << " regions");
      for (int query = 0; query < 4000; ++query) {
        const Box box = random_box(random, span + 50, query % 10 == 0 ? 2 * span : 30);
        REQUIRE(grid.meet(box) == meets_any(regions, box));
      }
    }
  }
}

TEST_CASE("changed regions meet on a shared side or corner, and never when empty", "[mprrt]") {
  const ChangedRegions grid({{{0, 0}, {10, 10}}, {{100, 100}, {120, 130}}});
  CHECK(grid.meet({{10, 10}, {15, 15}}));     // corner
  CHECK(grid.meet({{-5, 3}, {0, 4}}));        // left side
  CHECK(grid.meet({{50, 130}, {100, 200}}));  // the second region's corner, far cells
  CHECK_FALSE(grid.meet({{10.5, 0}, {99.5, 99}}));
  CHECK_FALSE(grid.meet({{-1e300, -1e300}, {-1, -1}}));
  const ChangedRegions none(std::vector<Box>{});
  CHECK(none.empty());
  CHECK_FALSE(none.meet({{-1e300, -1e300}, {1e300, 1e300}}));
}
