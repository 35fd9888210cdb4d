#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "geometry/exact/box_ops.h"
#include "geometry/maps/grid_to_boxes.h"
#include "geometry/maps/map_error.h"
#include "geometry/maps/map_reader.h"
#include "geometry/maps/movingai_map_reader.h"
#include "geometry/maps/pbm_map_reader.h"
#include "geometry/maps/text_map_reader.h"

namespace {

using namespace replan::geometry;

std::filesystem::path test_map(const std::string& name) {
  return std::filesystem::path(REPLAN_SOURCE_DIR) / "tests" / "data" / "maps" / name;
}

Map parse_text(const std::string& text, std::optional<double> robot_half_size = std::nullopt) {
  std::istringstream in(text);
  return replan::geometry::parse_text_map(in, "inline.rmap", robot_half_size);
}

// Runs `read`, which must throw a MapError at `line` with exactly `problem`.
template <typename Read>
void check_map_error(Read read, std::size_t line, const std::string& problem) {
  try {
    read();
    FAIL("no MapError thrown; expected line " << line << ": " << problem);
  } catch (const MapError& error) {
    CHECK(error.problem() == problem);
    CHECK(error.line() == line);
    const std::string location = line == 0 ? "" : ":" + std::to_string(line);
    CHECK(std::string(error.what()) == error.file() + location + ": " + problem);
  }
}

void check_file_error(const std::string& name, std::size_t line, const std::string& problem) {
  INFO(name);
  check_map_error([&] { replan::geometry::read_map(test_map(name)); }, line, problem);
}

void check_text_error(const std::string& text, std::size_t line, const std::string& problem) {
  INFO(text);
  check_map_error([&] { parse_text(text); }, line, problem);
}

// A checker of what `parse` refuses in a file given inline, as `data`, named `name`.
template <typename Parse>
auto inline_error_checker(Parse parse, std::string name) {
  return [parse, name](const std::string& data, std::size_t line, const std::string& problem) {
    INFO(data);
    std::istringstream in(data);
    check_map_error([&] { parse(in, name); }, line, problem);
  };
}

std::vector<Box> boxes_of(const Map& map) {
  std::vector<Box> boxes;
  for (const Obstacle& obstacle : map.obstacles) boxes.push_back(obstacle.box);
  return boxes;
}

void check_ids_are_indices(const Map& map) {
  for (std::size_t i = 0; i < map.obstacles.size(); ++i) CHECK(map.obstacles[i].id == i);
}

Box box(double xmin, double ymin, double xmax, double ymax) { return {{xmin, ymin}, {xmax, ymax}}; }

}  // namespace

TEST_CASE("MapError reads like a compiler diagnostic", "[map_reader]") {
  CHECK(std::string(MapError("a.rmap", 7, "unknown keyword").what()) == "a.rmap:7: unknown keyword");
  CHECK(std::string(MapError("a.rmap", 0, "cannot open the file").what()) == "a.rmap: cannot open the file");
}

TEST_CASE("text map: a hand-made map gives its rectangles in file order", "[map_reader]") {
  const Map map = replan::geometry::read_map(test_map("small.rmap"));
  CHECK(map.bounds == box(0, 0, 20, 10));
  CHECK(map.robot_half_size == 0.5);
  REQUIRE(map.start);
  CHECK(*map.start == Point{2.5, 2.5});
  REQUIRE(map.goal);
  CHECK(*map.goal == Point{19, 9});
  const std::vector<Obstacle> expected = {{0, box(4, 0, 6, 6), ObstacleKind::static_obstacle},
                                          {1, box(10, 4, 12.25, 10), ObstacleKind::hidden},
                                          {2, box(14, 2, 16, 3.5), ObstacleKind::static_obstacle}};
  CHECK(map.obstacles == expected);
  CHECK(map.source == test_map("small.rmap").string());
}

TEST_CASE("text map: optional lines may be left out", "[map_reader]") {
  const Map map = parse_text("replan-map 1\nbounds 3 4\n");
  CHECK(map.bounds == box(0, 0, 3, 4));
  CHECK(map.robot_half_size == 0);
  CHECK_FALSE(map.start);
  CHECK_FALSE(map.goal);
  CHECK(map.obstacles.empty());
}

TEST_CASE("text map: decimals become the nearest double", "[map_reader]") {
  const Map map = parse_text("replan-map 1\nbounds 10 10\nrect 0.1 1e-1 0.3 2.5E-1\t# tabs separate too\n");
  REQUIRE(map.obstacles.size() == 1);
  CHECK(map.obstacles[0].box == box(0.1, 0.1, 0.3, 0.25));
}

TEST_CASE("text map: a zero-width rectangle is a wall, not an error", "[map_reader]") {
  const Map map = parse_text("replan-map 1\nbounds 10 10\nrect 5 0 5 8\n");
  REQUIRE(map.obstacles.size() == 1);
  CHECK(map.obstacles[0].box == box(5, 0, 5, 8));
}

TEST_CASE("text map: malformed files name the line and the problem", "[map_reader]") {
  check_file_error("truncated.rmap", 4, "missing 'bounds' line (is the file truncated?)");
  check_file_error("unknown_keyword.rmap", 4,
                   "unknown keyword 'circle' (expected bounds, robot, start, goal, rect or hidden)");
  check_file_error("negative_size.rmap", 5, "rect has negative width: xmax 3 < xmin 8");
  check_file_error("nan.rmap", 4, "rect: 'nan' is not finite (NaN or infinity)");
  check_file_error("start_in_obstacle.rmap", 4,
                   "start (3, 5) is inside static obstacle 1 (line 6) inflated by the robot half-size 1");
  check_file_error("goal_outside.rmap", 4,
                   "goal (10.5, 3) puts the robot outside the bounds [0, 10] x [0, 10] or on their edge");
  check_file_error("no_header.rmap", 2, "missing header: the first line must be 'replan-map 1', got 'bounds'");
}

TEST_CASE("text map: every other problem is named too", "[map_reader]") {
  check_text_error("", 0, "missing header 'replan-map 1' (empty file)");
  check_text_error("# only a comment\n\n", 2, "missing header 'replan-map 1' (empty file)");
  check_text_error("replan-map 2\n", 1, "unsupported version '2' (this reader reads version 1)");
  check_text_error("replan-map\n", 1, "replan-map needs 1 version number, got 0");
  check_text_error("replan-map 1\nreplan-map 1\n", 2, "duplicate header 'replan-map'");
  check_text_error("replan-map 1\nbounds 10 10\nrect 1 2 3\n", 3, "rect needs 4 numbers, got 3");
  check_text_error("replan-map 1\nbounds 10 10\nrobot\n", 3, "robot needs 1 number, got 0");
  check_text_error("replan-map 1\nbounds 10 10 10\n", 2, "bounds needs 2 numbers, got 3");
  check_text_error("replan-map 1\nbounds 10 ten\n", 2, "bounds: 'ten' is not a number");
  check_text_error("replan-map 1\nbounds 10 1.5.2\n", 2, "bounds: '1.5.2' is not a number");
  check_text_error("replan-map 1\nbounds 10 inf\n", 2, "bounds: 'inf' is not finite (NaN or infinity)");
  check_text_error("replan-map 1\nbounds 10 1e999\n", 2, "bounds: '1e999' is out of the range of a double");
  check_text_error("replan-map 1\nbounds 0 10\n", 2, "bounds width must be positive, got 0");
  check_text_error("replan-map 1\nbounds 10 -1\n", 2, "bounds height must be positive, got -1");
  check_text_error("replan-map 1\nbounds 10 10\n\nbounds 5 5\n", 4, "duplicate bounds (first given on line 2)");
  check_text_error("replan-map 1\nbounds 10 10\nstart 1 1\nstart 2 2\n", 4, "duplicate start (first given on line 3)");
  check_text_error("replan-map 1\nbounds 10 10\nrobot 1\nrobot 1\n", 4, "duplicate robot (first given on line 3)");
  check_text_error("replan-map 1\nbounds 10 10\nrobot -0.5\n", 3, "robot half-size must be finite and >= 0, got -0.5");
  check_text_error("replan-map 1\nbounds 10 10\nhidden 1 5 2 4\n", 3, "hidden has negative height: ymax 4 < ymin 5");
  check_text_error("replan-map 1\nbounds 10 10\nstart -1 5\n", 3,
                   "start (-1, 5) puts the robot outside the bounds [0, 10] x [0, 10] or on their edge");
  // A robot of half-size 1 centred at x = 1 touches the map's left edge.
  check_text_error("replan-map 1\nbounds 10 10\nrobot 1\nstart 1 5\n", 4,
                   "start (1, 5) puts the robot outside the bounds [0, 10] x [0, 10] or on their edge");
  // Obstacles may come after the point they contain; touching an edge counts as inside.
  check_text_error("replan-map 1\ngoal 2 3\nbounds 10 10\nrect 0 0 1 1\nhidden 2 2 4 4\n", 2,
                   "goal (2, 3) is inside hidden obstacle 1 (line 5)");
}

TEST_CASE("text map: a robot half-size given by the caller replaces the file's", "[map_reader]") {
  MapReadOptions options;
  options.robot_half_size = 0.75;
  const Map map = replan::geometry::read_map(test_map("small.rmap"), options);
  CHECK(map.robot_half_size == 0.75);
  // Start (2.5, 2.5) is clear of rect 0 at x = 4 for a half-size of 0.5, but a half-size
  // of 1.5 grows that rect to touch it.
  options.robot_half_size = 1.5;
  check_map_error([&] { replan::geometry::read_map(test_map("small.rmap"), options); }, 5,
                  "start (2.5, 2.5) is inside static obstacle 0 (line 7) inflated by the robot half-size 1.5");
  options.robot_half_size = -1;
  check_map_error([&] { replan::geometry::read_map(test_map("small.rmap"), options); }, 0,
                  "robot half-size must be finite and >= 0, got -1");
}

TEST_CASE("text map: writing and reading back gives the same map", "[map_reader]") {
  Map map = replan::geometry::read_map(test_map("small.rmap"));
  // Numbers no short decimal holds must survive too.
  map.obstacles.push_back({3, box(0.1, 1.0 / 3, 2.0 / 3, 5 + 1e-12), ObstacleKind::hidden});
  map.obstacles.push_back({4, box(1e-300, 7, 123456789.123456789, 7), ObstacleKind::static_obstacle});
  map.robot_half_size = 0.1 + 0.2;
  std::stringstream text;
  replan::geometry::write_text_map(map, text);
  const Map back = replan::geometry::parse_text_map(text, map.source);
  CHECK(back.bounds == map.bounds);
  CHECK(back.obstacles == map.obstacles);
  CHECK(back.start == map.start);
  CHECK(back.goal == map.goal);
  CHECK(back.robot_half_size == map.robot_half_size);

  SECTION("a map without start and goal too") {
    map.start.reset();
    map.goal.reset();
    std::stringstream bare;
    replan::geometry::write_text_map(map, bare);
    const Map bare_back = replan::geometry::parse_text_map(bare, map.source);
    CHECK_FALSE(bare_back.start);
    CHECK_FALSE(bare_back.goal);
    CHECK(bare_back.obstacles == map.obstacles);
  }
  SECTION("what the format can't hold is refused") {
    map.obstacles[0].kind = ObstacleKind::moving;
    std::stringstream refused;
    CHECK_THROWS_AS(replan::geometry::write_text_map(map, refused), std::invalid_argument);
    CHECK(refused.str().empty());
  }
}

TEST_CASE("grid_to_boxes: small grids by hand", "[map_reader]") {
  SECTION("an empty grid has no boxes") { CHECK(replan::geometry::grid_to_boxes(OccupancyGrid(4, 3), 1).empty()); }
  SECTION("a full grid is one box") {
    OccupancyGrid grid(4, 3);
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 4; ++c) grid.set_blocked(c, r);
    }
    CHECK(replan::geometry::grid_to_boxes(grid, 0.5) == std::vector<Box>{box(0, 0, 2, 1.5)});
  }
  SECTION("runs merge only with identical runs of the next rows") {
    // ##.
    // ###
    // ###
    OccupancyGrid grid(3, 3);
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) grid.set_blocked(c, r, r > 0 || c < 2);
    }
    CHECK(replan::geometry::grid_to_boxes(grid, 1) == std::vector<Box>{box(0, 0, 2, 1), box(0, 1, 3, 3)});
  }
}

TEST_CASE("grid_to_boxes: on random grids the boxes tile exactly the blocked cells", "[map_reader]") {
  std::mt19937 random(2009);  // the engine's output is the same on every platform
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t width = 1 + random() % 40;
    const std::size_t height = 1 + random() % 30;
    const std::uint32_t density = random() % 101;  // percent of blocked cells
    OccupancyGrid grid(width, height);
    for (std::size_t r = 0; r < height; ++r) {
      for (std::size_t c = 0; c < width; ++c) grid.set_blocked(c, r, random() % 100 < density);
    }
    INFO("trial " << trial << ": " << width << " x " << height << ", " << density << "% blocked");
    const std::vector<Box> boxes = replan::geometry::grid_to_boxes(grid, 1);
    for (const Box& b : boxes) {
      // Whole cells inside the grid, so that testing cell centres tests cells.
      REQUIRE(b.min.x == std::floor(b.min.x));
      REQUIRE(b.min.y == std::floor(b.min.y));
      REQUIRE(b.max.x == std::floor(b.max.x));
      REQUIRE(b.max.y == std::floor(b.max.y));
      REQUIRE(0 <= b.min.x);
      REQUIRE(b.min.x < b.max.x);
      REQUIRE(b.max.x <= static_cast<double>(width));
      REQUIRE(0 <= b.min.y);
      REQUIRE(b.min.y < b.max.y);
      REQUIRE(b.max.y <= static_cast<double>(height));
    }
    std::size_t blocked_cells = 0;
    for (std::size_t r = 0; r < height; ++r) {
      for (std::size_t c = 0; c < width; ++c) {
        const Point centre{static_cast<double>(c) + 0.5, static_cast<double>(r) + 0.5};
        const auto covering = std::count_if(boxes.begin(), boxes.end(),
                                            [&](const Box& b) { return replan::geometry::contains(b, centre); });
        INFO("cell (" << c << ", " << r << ")");
        REQUIRE(covering == (grid.blocked(c, r) ? 1 : 0));
        blocked_cells += grid.blocked(c, r) ? 1 : 0;
      }
    }
    CHECK(boxes.size() <= blocked_cells);
  }
}

TEST_CASE("PBM: P1 and P4 give the same hand-worked rectangles", "[map_reader]") {
  // 11001     runs [0,2) in rows 0-1, [4,5) in row 0, [3,5) in rows 2-3
  // 11000
  // 00011
  // 00011
  const std::vector<Box> expected = {box(0, 0, 2, 2), box(4, 0, 5, 1), box(3, 2, 5, 4)};
  for (const char* name : {"small_p1.pbm", "small_p4.pbm"}) {
    INFO(name);
    const Map map = replan::geometry::read_map(test_map(name));
    CHECK(map.bounds == box(0, 0, 5, 4));
    CHECK(boxes_of(map) == expected);
    CHECK(std::all_of(map.obstacles.begin(), map.obstacles.end(),
                      [](const Obstacle& o) { return o.kind == ObstacleKind::static_obstacle; }));
    check_ids_are_indices(map);
    CHECK_FALSE(map.start);
    CHECK_FALSE(map.goal);
    CHECK(map.robot_half_size == 0);
  }
}

TEST_CASE("PBM: scale and robot half-size options", "[map_reader]") {
  MapReadOptions options;
  options.pbm_scale = 2.5;
  options.robot_half_size = 1;
  const Map map = replan::geometry::read_map(test_map("small_p4.pbm"), options);
  CHECK(map.bounds == box(0, 0, 12.5, 10));
  CHECK(boxes_of(map) == std::vector<Box>{box(0, 0, 5, 5), box(10, 0, 12.5, 2.5), box(7.5, 5, 12.5, 10)});
  CHECK(map.robot_half_size == 1);
  options.pbm_scale = 0;
  check_map_error([&] { replan::geometry::read_map(test_map("small_p4.pbm"), options); }, 0,
                  "PBM scale must be a positive finite number of map units per pixel");
}

TEST_CASE("PBM: malformed images", "[map_reader]") {
  check_file_error("bad_magic.pbm", 1, "bad magic number 'P2': not a PBM image (expected P1 or P4)");
  check_file_error("truncated_p1.pbm", 5, "truncated pixel data: expected 20 pixels, got 15");
  check_file_error("truncated_p4.pbm", 0, "truncated pixel data: expected 4 bytes, got 2");
  const auto check_pbm_error = inline_error_checker(
      [](std::istream& in, const std::string& name) { replan::geometry::parse_pbm_map(in, name); }, "inline.pbm");
  check_pbm_error("P1\n0 4\n", 2, "bad dimensions: the width must be positive, got 0");
  check_pbm_error("P1\n# comment\n4 -2\n", 3, "bad dimensions: the height must be a positive integer");
  check_pbm_error("P1 4x4\n", 1, "bad dimensions: the width must be a positive integer");
  check_pbm_error("P4\n5", 2, "truncated header: missing the height");
  check_pbm_error("P4 100000 100000\n", 1, "bad dimensions: 100000 x 100000 pixels is more than 1073741824");
  check_pbm_error("P1\n2 2\n1 0\n0 2\n", 4, "bad pixel '2' (expected 0 or 1)");
  check_pbm_error("", 1, "bad magic number '': not a PBM image (expected P1 or P4)");
}

TEST_CASE("MovingAI: a hand-made map gives its rectangles", "[map_reader]") {
  // ..@@..    row 0: [2,4)
  // ..@@.T    row 1: [2,4) and [5,6)
  // SGW...    row 2: [2,3)
  // O.....    row 3: [0,1)
  const Map map = replan::geometry::read_map(test_map("small.map"));
  CHECK(map.bounds == box(0, 0, 6, 4));
  CHECK(boxes_of(map) == std::vector<Box>{box(2, 0, 4, 2), box(5, 1, 6, 2), box(2, 2, 3, 3), box(0, 3, 1, 4)});
  check_ids_are_indices(map);
  CHECK(map.robot_half_size == 0);
  CHECK_FALSE(map.start);
}

TEST_CASE("MovingAI: malformed maps", "[map_reader]") {
  check_file_error("bad_row.map", 6, "row 1 has 5 cells, expected 6");
  check_file_error("bad_cell.map", 7, "unknown cell character 'X' in column 3 (expected one of . G S @ O T W)");
  check_file_error("too_few_rows.map", 7, "too few rows: expected 4, got 3");
  const auto check_movingai_error = inline_error_checker(
      [](std::istream& in, const std::string& name) { replan::geometry::parse_movingai_map(in, name); }, "inline.map");
  check_movingai_error("type\n", 1, "bad header: expected 'type octile', got 'type'");
  check_movingai_error("type octile\nheight x\n", 2, "bad header: height must be a positive integer, got 'x'");
  check_movingai_error("type octile\nheight 2\nwidth 2\n", 3, "bad header: missing the 'map' line");
  check_movingai_error("type octile\nwidth 2\nmap\n", 3, "bad header: 'map' before the 'height' line");
  check_movingai_error("type octile\nheight 2\nheight 2\n", 3, "bad header: duplicate height");
  check_movingai_error("type octile\nheight 1\nwidth 2\ncolour 3\n", 4,
                       "bad header: unexpected line 'colour 3' (expected height, width or map)");
  check_movingai_error("type octile\nheight 1\nwidth 2\nmap\n..\n@@\n", 6,
                       "unexpected line after the last row of the map (height 1)");
}

TEST_CASE("MovingAI: Windows line ends and trailing blank lines are accepted", "[map_reader]") {
  std::istringstream in("type octile\r\nheight 1\r\nwidth 3\r\nmap\r\n.@.\r\n\r\n");
  const Map map = replan::geometry::parse_movingai_map(in, "inline.map", 0.25);
  CHECK(boxes_of(map) == std::vector<Box>{box(1, 0, 2, 1)});
  CHECK(map.robot_half_size == 0.25);
}

TEST_CASE("MovingAI: scenarios map cells to their centres", "[map_reader]") {
  const std::vector<replan::geometry::MovingAiScenario> scenarios =
      replan::geometry::read_movingai_scenarios(test_map("small.scen"));
  const std::vector<replan::geometry::MovingAiScenario> expected = {
      {0, "small.map", 6, 4, {0.5, 0.5}, {5.5, 3.5}, 7.82842712, 2},
      {1, "small.map", 6, 4, {1.5, 2.5}, {4.5, 0.5}, 4.41421356, 3}};
  CHECK(scenarios == expected);
}

TEST_CASE("MovingAI: malformed scenarios", "[map_reader]") {
  const auto check_scen_error = inline_error_checker(
      [](std::istream& in, const std::string& name) { replan::geometry::parse_movingai_scenarios(in, name); },
      "inline.scen");
  check_scen_error("", 0, "bad header: empty file, expected 'version 1'");
  check_scen_error("version 2\n", 1, "bad header: expected 'version 1', got 'version 2'");
  check_scen_error("version 1\n0\tm.map\t6\t4\t0\t0\t5\t3\n", 2,
                   "bad scenario: expected 9 tab-separated fields, got 8");
  check_scen_error("version 1\n\n0 m.map 6 4 0 0 5 3 7\n", 3, "bad scenario: expected 9 tab-separated fields, got 1");
  check_scen_error("version 1\n0\tm.map\t6\t4\t6\t0\t5\t3\t7\n", 2,
                   "bad scenario: start x must be an integer in [0, 6), got '6'");
  check_scen_error("version 1\n0\tm.map\t6\t0\t1\t0\t5\t3\t7\n", 2,
                   "bad scenario: height must be a positive integer, got '0'");
  check_scen_error("version 1\nfirst\tm.map\t6\t4\t1\t0\t5\t3\t7\n", 2,
                   "bad scenario: bucket must be an integer, got 'first'");
  check_scen_error("version 1\n0\tm.map\t6\t4\t1\t0\t5\t3\tnan\n", 2,
                   "bad scenario: optimal length must be a finite number >= 0, got 'nan'");
}

TEST_CASE("read_map: the content decides the format, the extension only when it can't", "[map_reader]") {
  const std::filesystem::path directory = std::filesystem::temp_directory_path();
  const auto write_file = [&](const std::string& name, const std::string& content) {
    const std::filesystem::path path = directory / name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
  };
  const std::filesystem::path movingai_as_txt =
      write_file("replan_map_reader_test_grid.txt", "type octile\nheight 1\nwidth 2\nmap\n@.\n");
  CHECK(boxes_of(replan::geometry::read_map(movingai_as_txt)) == std::vector<Box>{box(0, 0, 1, 1)});
  const std::filesystem::path text_as_pbm =
      write_file("replan_map_reader_test_text.pbm", "# comment first\n\nreplan-map 1\nbounds 2 2\nrect 0 0 1 1\n");
  CHECK(boxes_of(replan::geometry::read_map(text_as_pbm)) == std::vector<Box>{box(0, 0, 1, 1)});
  const std::filesystem::path unknown = write_file("replan_map_reader_test_unknown.dat", "hello\n");
  check_map_error(
      [&] { replan::geometry::read_map(unknown); }, 0,
      "unknown map format: expected a replan text map (.rmap), a PBM image (.pbm) or a MovingAI map (.map)");
  for (const auto& path : {movingai_as_txt, text_as_pbm, unknown}) std::filesystem::remove(path);

  check_map_error([&] { replan::geometry::read_map(test_map("does_not_exist.rmap")); }, 0, "cannot open the file");
}

TEST_CASE("every bundled map loads and has obstacles", "[map_reader]") {
  const std::filesystem::path directory = std::filesystem::path(REPLAN_SOURCE_DIR) / "data" / "maps";
  std::size_t map_count = 0;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(directory)) {
    const std::string extension = entry.path().extension().string();
    if (extension != ".rmap" && extension != ".pbm" && extension != ".map") continue;
    ++map_count;
    INFO(entry.path().string());
    Map map;
    REQUIRE_NOTHROW(map = replan::geometry::read_map(entry.path()));
    CHECK_FALSE(map.obstacles.empty());
    check_ids_are_indices(map);
  }
  CHECK(map_count >= 1);
}

TEST_CASE("a PBM scale that makes the bounds infinite is refused", "[map_reader]") {
  // 200 pixels of 1e306 units: 2e308 is beyond the largest double.
  std::istringstream in("P1\n200 1\n" + std::string(200, '0') + "\n");
  check_map_error(
      [&] {
        replan::geometry::parse_pbm_map(in, "inline.pbm", {1e306, 0});
      },
      0, "200 x 1 pixels at scale 1e+306 give a map without finite bounds");
}

TEST_CASE("an endless map file is refused once it passes the size limit", "[map_reader]") {
  check_map_error([] { replan::geometry::read_map("/dev/zero"); }, 0, "larger than 64 MiB: not a map replan reads");
}

TEST_CASE("an empty map path is refused by name", "[map_reader]") {
  check_map_error([] { replan::geometry::read_map(""); }, 0, "no map file named (an empty path)");
}
