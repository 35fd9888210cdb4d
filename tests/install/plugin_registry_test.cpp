#include <catch2/catch.hpp>
#include <fstream>

#include "planners/catalogue/planner_registry.h"
#include "planners/catalogue/plugin_loader.h"
#include "support/test_files.h"

using replan::planners::PlannerDescription;
using replan::planners::PlannerRegistry;

namespace {

PlannerDescription named(std::string name) {
  PlannerDescription planner;
  planner.name = std::move(name);
  planner.make = [](replan::planners::PlannerSetup) { return std::unique_ptr<replan::planners::Planner>(); };
  return planner;
}

}  // namespace

TEST_CASE("a plugin's registry refuses names the command line could not tell apart", "[plugin]") {
  PlannerRegistry registry;
  registry.add(named("straight-line"));
  CHECK_THROWS_WITH(registry.add(named("straight-line")), Catch::Contains("added twice"));
  CHECK_THROWS_WITH(registry.add(named("")), Catch::Contains("needs a name"));
  CHECK_THROWS_WITH(registry.add(named("a,b")), Catch::Contains("no comma"));
  CHECK_THROWS_WITH(registry.add(named("a b")), Catch::Contains("white space"));
  CHECK_THROWS_WITH(registry.add(named("ompl:Mine")), Catch::Contains("OMPL"));
  PlannerDescription unmade = named("unmade");
  unmade.make = nullptr;
  CHECK_THROWS_WITH(registry.add(unmade), Catch::Contains("no make"));
  REQUIRE(registry.planners().size() == 1);
  CHECK(registry.planners()[0].name == "straight-line");
}

TEST_CASE("a plugin's content hash is 64-bit FNV-1a", "[plugin]") {
  const auto folder = replan::test_support::fresh_folder("plugin-hash");
  const auto hash_of = [&folder](const std::string& bytes) {
    const auto file = folder / "bytes";
    std::ofstream(file, std::ios::binary) << bytes;
    return replan::planners::file_content_hash(file);
  };
  // The test vectors of the FNV specification (draft-eastlake-fnv).
  CHECK(hash_of("") == "fnv1a64:cbf29ce484222325");
  CHECK(hash_of("a") == "fnv1a64:af63dc4c8601ec8c");
  CHECK(hash_of("foobar") == "fnv1a64:85944171f73967e8");
  CHECK_THROWS_WITH(replan::planners::file_content_hash(folder / "absent"), Catch::Contains("cannot be read"));
  std::filesystem::remove_all(folder);
}

TEST_CASE("a missing plugin file is refused by name", "[plugin]") {
  CHECK_THROWS_WITH(replan::planners::load_plugin("no/such/libplugin.so"),
                    Catch::Contains("plugin no/such/libplugin.so: no such file"));
}
