#include <catch2/catch.hpp>
#include <sstream>

#include "experiments/cli/describe_command.h"

using replan::experiments::closest_name;
using replan::experiments::edit_distance;
using replan::experiments::run_describe;

TEST_CASE("edit distance counts single-character insertions, deletions and substitutions", "[describe]") {
  CHECK(edit_distance("", "") == 0);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("abc", "") == 3);
  // The textbook case: k->s, e->i, insert g.
  CHECK(edit_distance("kitten", "sitting") == 3);
  // A swap of neighbours is two substitutions.
  CHECK(edit_distance("mutlistage", "multistage") == 2);
  CHECK(edit_distance("rrt", "rrt-connect") == 8);
}

TEST_CASE("a misspelt name is offered the nearest, a far one nothing", "[describe]") {
  const std::vector<std::string> names{"rrt", "rrt-connect", "multistage", "epn"};
  CHECK(closest_name("mutlistage", names) == "multistage");
  CHECK(closest_name("rrt-conect", names) == "rrt-connect");
  CHECK(closest_name("rtt", names) == "rrt");
  CHECK_FALSE(closest_name("voronoi", names));
}

TEST_CASE("describe lists every parameter of multistage with default and range", "[describe]") {
  std::ostringstream out;
  run_describe("multistage", out);
  // multistage declares vicinity (40 in [1, 400]) and restart_seconds (1 in [0.05, 300]).
  CHECK_THAT(out.str(), Catch::StartsWith("multistage: "));
  CHECK_THAT(out.str(), Catch::Contains("  vicinity = 40, in [1, 400]\n"));
  CHECK_THAT(out.str(), Catch::Contains("  restart_seconds = 1, in [0.05, 300]\n"));
}

TEST_CASE("describe refuses an unknown planner with the nearest name", "[describe]") {
  std::ostringstream out;
  CHECK_THROWS_WITH(run_describe("mutlistage", out), Catch::Contains("did you mean 'multistage'?"));
  CHECK_THROWS_WITH(run_describe("voronoi", out), !Catch::Contains("did you mean"));
#ifdef REPLAN_WITH_OMPL
  CHECK_THROWS_WITH(run_describe("ompl:RRTConect", out), Catch::EndsWith("did you mean 'ompl:RRTConnect'?"));
#endif
}
