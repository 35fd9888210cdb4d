#include <catch2/catch.hpp>

#include "experiments/runner/experiment_manifest.h"
#include "support/test_files.h"

using replan::experiments::Manifest;
using replan::experiments::ScenarioSettings;

namespace {

ScenarioSettings with_plugin(const std::string& hash) {
  ScenarioSettings settings;
  settings.keys["seed"] = "1";
  settings.planners["straight-line"] = {};
  settings.planners["rrt-connect"] = {};
  settings.plugins["straight-line"] = {"/plugins/libstraight_line.so", hash};
  return settings;
}

}  // namespace

TEST_CASE("a resumed experiment refuses a plugin planner from another build", "[plugin][manifest]") {
  Manifest manifest;
  manifest.add_scenario("static-map1", with_plugin("fnv1a64:0000000000000001"));
  CHECK_NOTHROW(manifest.add_scenario("static-map1", with_plugin("fnv1a64:0000000000000001")));
  CHECK_THROWS_WITH(manifest.add_scenario("static-map1", with_plugin("fnv1a64:0000000000000002")),
                    Catch::Contains("planner straight-line was plugin /plugins/libstraight_line.so with hash "
                                    "fnv1a64:0000000000000001, now plugin /plugins/libstraight_line.so with hash "
                                    "fnv1a64:0000000000000002"));
  SECTION("or a built-in planner where a plugin's ran") {
    ScenarioSettings built_in = with_plugin("");
    built_in.plugins.clear();
    CHECK_THROWS_WITH(manifest.add_scenario("static-map1", built_in),
                      Catch::Contains("planner straight-line was plugin"));
  }
  SECTION("but not a run without the plugin planner") {
    ScenarioSettings without = with_plugin("");
    without.planners.erase("straight-line");
    without.plugins.clear();
    CHECK_NOTHROW(manifest.add_scenario("static-map1", without));
  }
}

TEST_CASE("the manifest keeps each plugin's file and hash", "[plugin][manifest]") {
  const auto folder = replan::test_support::fresh_folder("plugin-manifest");
  Manifest manifest;
  manifest.add_scenario("static-map1", with_plugin("fnv1a64:00000000000000ff"));
  replan::experiments::write_manifest(manifest, folder);
  const auto read = replan::experiments::read_manifest(folder);
  REQUIRE(read);
  const auto& plugins = read->scenarios.at("static-map1").plugins;
  REQUIRE(plugins.size() == 1);
  CHECK(plugins.at("straight-line").file == "/plugins/libstraight_line.so");
  CHECK(plugins.at("straight-line").hash == "fnv1a64:00000000000000ff");
  CHECK_FALSE(read->scenarios.at("static-map1").planners.contains("plugins"));
  std::filesystem::remove_all(folder);
}
