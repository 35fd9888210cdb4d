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
