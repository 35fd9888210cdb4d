#include "experiments/cli/verify_command.h"

#include <catch2/catch.hpp>
#include <sstream>
#include <string>

using replan::experiments::read_path_file;
using replan::experiments::run_verify;
using replan::experiments::VerifyOptions;

namespace {

std::string source(const std::string& relative) { return std::string(REPLAN_SOURCE_DIR) + "/" + relative; }

}  // namespace

TEST_CASE("path files: one waypoint a line, comments and blank lines skipped", "[verify]") {
  const auto waypoints = read_path_file(source("tests/data/paths/free.path"));
  REQUIRE(waypoints.size() == 3);
  CHECK(waypoints[1] == replan::geometry::Point{100, 50});
  CHECK(waypoints[2] == replan::geometry::Point{100, 80});
}

TEST_CASE("bad path files are refused naming the file and line", "[verify]") {
  CHECK_THROWS_WITH(read_path_file(source("tests/data/paths/bad-line.path")),
                    Catch::Contains("bad-line.path:3: expected a waypoint 'x y', got 3 numbers"));
  CHECK_THROWS_WITH(read_path_file(source("tests/data/paths/nan.path")), Catch::Contains("nan.path:2: "));
  CHECK_THROWS_WITH(read_path_file(source("tests/data/paths/one-waypoint.path")),
                    Catch::Contains("at least two waypoints"));
}

TEST_CASE("verify reports each colliding segment with its obstacle and depth", "[verify]") {
  // Map 1's wall 0 is [199, 200] x [0, 99]; inflated by the robot's 5 it is [194, 205] x
  // [-5, 104], and y = 50 crosses it 5.5 deep at x = 199.5.
  VerifyOptions options{source("data/maps/office.rmap"), source("tests/data/paths/through-wall.path"), {}, 1};
  std::ostringstream out;
  CHECK(run_verify(options, out) == 1);
  CHECK(out.str() == "segment 2 (150 50 -> 250 50): obstacle 0, penetration 5.5\nin collision: 1 of 3 segments\n");

  options.path = source("tests/data/paths/free.path");
  std::ostringstream free;
  CHECK(run_verify(options, free) == 0);
  CHECK(free.str() == "free: all 2 segments\n");

  // A larger robot: the wall's inflation is [189, 210], so 10.5 deep.
  options.path = source("tests/data/paths/through-wall.path");
  options.robot_half_size = 10;
  std::ostringstream larger;
  run_verify(options, larger);
  CHECK_THAT(larger.str(), Catch::StartsWith("segment 2 (150 50 -> 250 50): obstacle 0, penetration 10.5\n"));
}
