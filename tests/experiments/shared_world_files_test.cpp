#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "experiments/runner/experiment_file.h"
#include "experiments/sim/true_world_setup.h"
#include "support/scratch_folder.h"

namespace fs = std::filesystem;
using namespace replan::experiments;

namespace {

const replan::test_support::ScratchFolder scratch("shared-world-files-test");

}  // namespace

TEST_CASE("while a SharedWorldFiles lives the map comes from memory, afterwards from its file again", "[sim][shared]") {
  const ExperimentFile experiment =
      read_experiment_file(fs::path(REPLAN_SOURCE_DIR) / "tests/data/experiments/tiny.toml");
  const auto corridor = std::ranges::find(experiment.scenarios, std::string("tiny-corridor"), &Scenario::name);
  REQUIRE(corridor != experiment.scenarios.end());
  Scenario scenario = *corridor;
  const fs::path folder = scratch.fresh("map");
  fs::create_directories(folder);
  scenario.map = folder / "corridor.rmap";
  fs::copy_file(corridor->map, scenario.map);
  const replan::geometry::Map original = load_true_map(scenario);
  {
    const SharedWorldFiles shared({&scenario});
    // A map that no longer reads: only a copy held in memory can answer.
    std::ofstream(scenario.map, std::ios::trunc) << "not a map\n";
    const replan::geometry::Map held = load_true_map(scenario);
    CHECK(held.obstacles.size() == original.obstacles.size());
    CHECK(held.start == original.start);
    CHECK(held.goal == original.goal);
  }
  CHECK_THROWS(load_true_map(scenario));
}

TEST_CASE("the shared obstacle index serves only the map it was built from", "[sim][shared]") {
  const ExperimentFile experiment =
      read_experiment_file(fs::path(REPLAN_SOURCE_DIR) / "tests/data/experiments/tiny.toml");
  const auto corridor = std::ranges::find(experiment.scenarios, std::string("tiny-corridor"), &Scenario::name);
  REQUIRE(corridor != experiment.scenarios.end());
  using replan::geometry::HiddenObstacles;
  using replan::geometry::Point;
  // corridor.rmap: robot half-size 1 and one hidden block [50, 55] x [0, 20], so the robot
  // collides at x in [49, 56] below y = 21.
  const Point in_block{52.5, 10}, left_of_block{22.5, 10};
  const SharedWorldFiles shared({&*corridor});
  const replan::geometry::Map held = load_true_map(*corridor);

  const auto every = load_collision_checker(held, 1, HiddenObstacles::included);
  const auto known = load_collision_checker(held, 1, HiddenObstacles::excluded);
  CHECK_FALSE(every.is_free(in_block));
  CHECK(every.is_free(left_of_block));
  CHECK(known.is_free(in_block));
  CHECK(every.collision_checks() == 2);  // a copy of its own: the counts start at zero
  // A square of half-size 3 collides from x = 47 on.
  CHECK_FALSE(load_collision_checker(held, 3, HiddenObstacles::included).is_free(Point{47.5, 10}));
  CHECK(every.is_free(Point{47.5, 10}));

  // The same scenario with its block moved 30 to the left: not the map shared.
  replan::geometry::Map moved = held;
  moved.obstacles.front().box = {{20, 0}, {25, 20}};
  const auto moved_world = load_collision_checker(moved, 1, HiddenObstacles::included);
  CHECK(moved_world.is_free(in_block));
  CHECK_FALSE(moved_world.is_free(left_of_block));
}
