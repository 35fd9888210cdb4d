#include <catch2/catch.hpp>

#include "experiments/cli/data_paths.h"
#include "support/test_files.h"

using replan::experiments::data_paths;
namespace fs = std::filesystem;

TEST_CASE("the data root: the environment first, then an installed tree, then the source tree", "[data-paths]") {
  const fs::path prefix = replan::test_support::fresh_folder("data-paths");
  const fs::path program = prefix / "bin" / "replan";
  const fs::path source_tree = "/the/source/tree";
  SECTION("a program outside an installed tree falls back to the source tree") {
    CHECK(data_paths("", program, source_tree).root == source_tree);
    CHECK(data_paths("", "", source_tree).root == source_tree);
  }
  SECTION("an installed tree is PREFIX/share/replan beside PREFIX/bin") {
    fs::create_directories(prefix / "share" / "replan" / "data" / "reference");
    const auto paths = data_paths("", program, source_tree);
    CHECK(paths.root == prefix / "share" / "replan");
    CHECK(paths.reference() == prefix / "share" / "replan" / "data" / "reference");
    CHECK(paths.plots() == prefix / "share" / "replan" / "experiments" / "report" / "plots");
    CHECK(paths.paper() == prefix / "share" / "replan" / "paper");
    CHECK(paths.experiments() == prefix / "share" / "replan" / "data" / "experiments");
    SECTION("and REPLAN_DATA_DIR wins over it") {
      CHECK(data_paths("/elsewhere", program, source_tree).root == "/elsewhere");
    }
  }
  fs::remove_all(prefix);
}
