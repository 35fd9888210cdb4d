#include <catch2/catch.hpp>

#include "planners/catalogue/planner_catalogue.h"
#include "support/planner_harness.h"

TEST_CASE("RRT-Connect finds certified paths on both thesis maps", "[rrt-connect]") {
  const auto& planner = *replan::planners::find_planner("rrt-connect");
  for (const std::string map : {"data/maps/office.rmap", "data/maps/800.rmap"}) {
    const auto result = replan::testing::plan_on_static_map(planner, map, 100);
    INFO(map);
    CHECK(result.uncertified == 0);
    CHECK(result.certified >= 97);
  }
}
