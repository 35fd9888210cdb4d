#include <catch2/catch.hpp>
#include <filesystem>

#include "architecture/layers.h"
#include "support/test_files.h"

using replan::test_support::layer_violations;
using replan::test_support::layers;
using replan::test_support::source;

TEST_CASE("every source file includes only its own layer and the layers below it", "[architecture]") {
  std::size_t files = 0;
  for (const char* top : {"geometry", "planners", "experiments"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(source(top))) {
      const auto extension = entry.path().extension();
      if (extension != ".h" && extension != ".cpp") continue;
      const std::string relative = std::filesystem::relative(entry.path(), source("")).generic_string();
      // Out-of-tree examples build against the installed package, not as a layer.
      if (relative.starts_with("planners/examples/")) continue;
      ++files;
      for (const auto& violation : layer_violations(relative, replan::test_support::contents(entry.path()))) {
        FAIL_CHECK(violation.file << ":" << violation.line << " includes " << violation.included);
      }
    }
  }
  CHECK(files > 100);
}

TEST_CASE("the layering check catches a reverse include", "[architecture]") {
  SECTION("a lower layer including a higher one") {
    const auto violations = layer_violations("experiments/sim/world.cpp",
                                             "#include \"experiments/sim/world.h\"\n"
                                             "#include \"geometry/base/random.h\"\n"
                                             "#include \"experiments/report/statistics.h\"\n");
    REQUIRE(violations.size() == 1);
    CHECK(violations[0].line == 3);
    CHECK(violations[0].included == "experiments/report/statistics.h");
  }
  SECTION("a planner family including the catalogue above it") {
    CHECK(layer_violations("planners/rrt/rrt.h", "#include \"planners/catalogue/planner_catalogue.h\"\n").size() == 1);
  }
  SECTION("two sibling families") {
    CHECK(layer_violations("planners/drrt/drrt.cpp", "  #  include \"planners/mprrt/forest.h\"\n").size() == 1);
  }
  SECTION("geometry including planners") {
    CHECK(layer_violations("geometry/exact/box_ops.cpp", "#include \"planners/core/path.h\"\n").size() == 1);
  }
  SECTION("a file in an undeclared folder") { CHECK(layer_violations("experiments/misc/helper.cpp", "").size() == 1); }
  SECTION("allowed includes pass") {
    CHECK(layer_violations("experiments/cli/main.cpp",
                           "#include \"experiments/report/paper.h\"\n"
                           "#include <vector>\n#include \"experiments/program_version.h\"\n")
              .empty());
  }
}
