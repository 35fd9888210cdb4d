#include "experiments/sim/moving_obstacle_starts.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

namespace {

using replan::Random;
using namespace replan::experiments;
using namespace replan::geometry;

// A room [0, 100]^2 with a block at [40, 60]^2; the robot at (10, 10), half-size 1.
Map room() {
  Map map;
  map.bounds = {{0, 0}, {100, 100}};
  map.obstacles.push_back({0, {{40, 40}, {60, 60}}, ObstacleKind::static_obstacle});
  return map;
}

StartPlacement placement_of(std::size_t count) {
  StartPlacement placement;
  placement.count = count;
  placement.half_size = 1;
  placement.robot = {{10, 10}, 1};
  placement.given_origins = {"f.moving.txt:2", "f.moving.txt:3"};
  return placement;
}

std::string refusal(const std::vector<Square>& given) {
  Random random(1);
  try {
    complete_starts(room(), given, placement_of(given.size()), random);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("a misplaced given square names its file and line", "[starts]") {
  const std::string message = refusal({{{80, 80}, 1}, {{50, 50}, 1}});
  CHECK(message ==
        "f.moving.txt:3: moving obstacle 1 at (50, 50) with half-size 1 lies inside an obstacle or outside "
        "the map");
}

TEST_CASE("a given square on the robot is refused", "[starts]") {
  // (11.5, 10) with half-size 1 overlaps the robot's square [9, 11]^2.
  CHECK(
      refusal({{{11.5, 10}, 1}}) ==
      "f.moving.txt:2: moving obstacle 0 at (11.5, 10) with half-size 1 starts on the robot, which starts at (10, 10)");
  // Touching it is a contact too: the squares are closed.
  CHECK(refusal({{{12, 10}, 1}}) != "accepted");
  CHECK(refusal({{{12.25, 10}, 1}}) == "accepted");
}

TEST_CASE("a huge given square is refused at once, without an unbounded search", "[starts]") {
  for (const double half_size : {1000.0, 3000.0, 1e9}) {
    CAPTURE(half_size);
    const auto before = std::chrono::steady_clock::now();
    CHECK(refusal({{{50, 90}, half_size}}).find("lies inside an obstacle or outside the map") != std::string::npos);
    CHECK(std::chrono::steady_clock::now() - before < std::chrono::seconds(2));
  }
}
