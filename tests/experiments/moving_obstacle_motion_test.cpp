// The moving obstacles' motion: checked against the exact rational oracle and every
// rectangle of the true map, on the thesis's maps with the figures' positions.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "experiments/sim/moving_obstacle_motion.h"
#include "experiments/sim/moving_obstacle_starts.h"
#include "geometry/exact/box_ops.h"
#include "geometry/maps/map_reader.h"
#include "support/exact_oracle.h"

using replan::Random;
using namespace replan::experiments;
using namespace replan::geometry;

namespace {

// The default scenario's: robot speed 150, obstacles at 10 % to 55 % of it, 20 ticks a second.
constexpr double min_speed = 15;
constexpr double max_speed = 82.5;
constexpr double mean_run_seconds = 1;
constexpr double tick = 0.05;
constexpr double figure_half_size = 5;

std::string source_path(const std::string& relative) { return std::string(REPLAN_SOURCE_DIR) + "/" + relative; }

Map bundled_map(const std::string& name) { return replan::geometry::read_map(source_path("data/maps/" + name)); }

// `x y half_size` a line, '#' comments.
std::vector<Square> figure_positions(const std::string& name) {
  std::ifstream file(source_path("data/maps/" + name));
  REQUIRE(file);
  std::vector<Square> squares;
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream fields(line.substr(0, line.find('#')));
    Square square;
    if (fields >> square.centre.x >> square.centre.y >> square.half_size) squares.push_back(square);
  }
  return squares;
}

StartPlacement thirty_squares(const Map& map) {
  return {30, figure_half_size, {*map.start, map.robot_half_size}, 4 * figure_half_size, {}};
}

double length(Point v) { return std::hypot(v.x, v.y); }

bool touches_a_rectangle(const Box& footprint, const Map& map) {
  for (const Obstacle& obstacle : map.obstacles) {
    if (replan::geometry::overlaps(footprint, obstacle.box)) return true;
  }
  return false;
}

bool strictly_inside(const Box& footprint, const Box& bounds) {
  return bounds.min.x < footprint.min.x && footprint.max.x < bounds.max.x && bounds.min.y < footprint.min.y &&
         footprint.max.y < bounds.max.y;
}

struct Violations {
  std::size_t touching = 0;       // a footprint overlaps a rectangle or leaves the bounds
  std::size_t swept_blocked = 0;  // the oracle finds the step's swept square in collision
  std::size_t wrong_length = 0;   // a step neither zero nor speed * tick long
  std::size_t waits = 0;          // steps of length zero
};

// Runs the motion, checking every tick by routes independent of the collision checker.
Violations run_checked(const Map& map, const std::vector<Square>& starts, std::size_t ticks, std::uint64_t seed) {
  Map exact_map = map;
  exact_map.robot_half_size = figure_half_size;
  const replan::testing::ExactWorld oracle(exact_map, true);
  MovingObstacleMotion motion(map, starts, min_speed, max_speed, mean_run_seconds, Random(seed));
  Violations violations;
  for (std::size_t t = 0; t < ticks; ++t) {
    std::vector<Point> before(motion.size());
    for (std::size_t i = 0; i < motion.size(); ++i) before[i] = motion.centre(i);
    motion.advance(tick);
    for (std::size_t i = 0; i < motion.size(); ++i) {
      const Box footprint = motion.footprint(i);
      if (touches_a_rectangle(footprint, map) || !strictly_inside(footprint, map.bounds)) ++violations.touching;
      if (!oracle.is_free({before[i], motion.centre(i)})) ++violations.swept_blocked;
      const Point step = motion.displacement_last_tick(i);
      if (step == Point{0, 0}) {
        ++violations.waits;
      } else if (std::abs(length(step) - motion.speed(i) * tick) > 1e-12 * max_speed) {
        ++violations.wrong_length;
      }
    }
  }
  return violations;
}

// A closed room [0, 100]^2 with a wall from top to bottom at x in [60, 62].
Map walled_room() {
  Map map;
  map.bounds = {{0, 0}, {100, 100}};
  map.obstacles.push_back({0, {{60, 0}, {62, 100}}, ObstacleKind::static_obstacle});
  return map;
}

std::vector<std::vector<Point>> trajectories(const Map& map, const std::vector<Square>& starts, std::uint64_t seed,
                                             std::size_t ticks) {
  MovingObstacleMotion motion(map, starts, min_speed, max_speed, mean_run_seconds, Random(seed));
  std::vector<std::vector<Point>> paths(motion.size());
  for (std::size_t t = 0; t < ticks; ++t) {
    motion.advance(tick);
    for (std::size_t i = 0; i < motion.size(); ++i) paths[i].push_back(motion.centre(i));
  }
  return paths;
}

}  // namespace

TEST_CASE("moving obstacles never touch a wall or leave the map, on both maps from the figures", "[motion]") {
  for (const auto& [map_name, positions] :
       {std::pair{"office.rmap", "office-dynamic.moving.txt"}, std::pair{"800.rmap", "800-dynamic.moving.txt"}}) {
    CAPTURE(map_name);
    const Map map = bundled_map(map_name);
    Random placement_random(1);
    const std::vector<Square> starts =
        complete_starts(map, figure_positions(positions), thirty_squares(map), placement_random);
    REQUIRE(starts.size() == 30);
    const Violations violations = run_checked(map, starts, 10'000, 7);
    CHECK(violations.touching == 0);
    CHECK(violations.swept_blocked == 0);
    CHECK(violations.wrong_length == 0);
    CHECK(violations.waits < 30 * 10'000 / 100);  // boxed-in ticks are rare
  }
}

TEST_CASE("hidden obstacles stop moving obstacles as walls do", "[motion]") {
  for (const char* map_name : {"office-partial.rmap", "800-partial.rmap"}) {
    CAPTURE(map_name);
    const Map map = bundled_map(map_name);
    Random placement_random(2);
    const std::vector<Square> starts = complete_starts(map, {}, thirty_squares(map), placement_random);
    const Violations violations = run_checked(map, starts, 10'000, 11);
    CHECK(violations.touching == 0);
    CHECK(violations.swept_blocked == 0);
    CHECK(violations.wrong_length == 0);
  }
}

TEST_CASE("speeds are drawn in the range, and differ", "[motion]") {
  const Map map = bundled_map("office.rmap");
  Random placement_random(3);
  const std::vector<Square> starts = complete_starts(map, {}, thirty_squares(map), placement_random);
  const MovingObstacleMotion motion(map, starts, min_speed, max_speed, mean_run_seconds, Random(5));
  std::set<double> speeds;
  for (std::size_t i = 0; i < motion.size(); ++i) {
    CHECK(min_speed <= motion.speed(i));
    CHECK(motion.speed(i) <= max_speed);
    speeds.insert(motion.speed(i));
  }
  CHECK(speeds.size() == 30);
}

TEST_CASE("the same seed gives the same trajectories, another seed others", "[motion]") {
  const Map map = bundled_map("office.rmap");
  const std::vector<Square> starts = figure_positions("office-dynamic.moving.txt");
  Random placement_random(4);
  const std::vector<Square> free_starts = complete_starts(map, starts, thirty_squares(map), placement_random);
  const auto first = trajectories(map, free_starts, 21, 2'000);
  CHECK(trajectories(map, free_starts, 21, 2'000) == first);
  const auto other = trajectories(map, free_starts, 22, 2'000);
  for (std::size_t i = 0; i < first.size(); ++i) CHECK(other[i].back() != first[i].back());
}

TEST_CASE("moving obstacles reflect specularly off walls and come back", "[motion]") {
  const Map map = walled_room();
  const std::vector<Square> starts{{{30, 50}, 5}, {{15, 20}, 5}, {{45, 85}, 3}};
  // Runs long enough that headings change only at walls.
  MovingObstacleMotion motion(map, starts, min_speed, max_speed, 1e9, Random(8));
  std::vector<Point> previous(motion.size());
  std::vector<std::size_t> from_wall(motion.size()), from_border(motion.size());
  for (std::size_t t = 0; t < 4'000; ++t) {
    motion.advance(tick);
    for (std::size_t i = 0; i < motion.size(); ++i) {
      const Point step = motion.displacement_last_tick(i);
      REQUIRE(step != Point{0, 0});
      REQUIRE(motion.footprint(i).max.x < 60);  // never through the wall
      if (t > 0) {
        // Between reflections the step stays; at one it is mirrored in x, y or both.
        // Positions are rounded, so steps agree to rounding only.
        CHECK(std::abs(std::abs(step.x) - std::abs(previous[i].x)) < 1e-12);
        CHECK(std::abs(std::abs(step.y) - std::abs(previous[i].y)) < 1e-12);
        if (previous[i].x > 0 && step.x < 0 && motion.footprint(i).max.x > 55) ++from_wall[i];
        if (previous[i].x < 0 && step.x > 0 && motion.footprint(i).min.x < 5) ++from_border[i];
      }
      previous[i] = step;
    }
  }
  for (std::size_t i = 0; i < motion.size(); ++i) {
    CAPTURE(i);
    CHECK(from_wall[i] > 2);    // came back from the wall
    CHECK(from_border[i] > 2);  // and from the map's border
  }
}

TEST_CASE("an obstacle driven into a dead end comes back out", "[motion]") {
  // A corridor one unit wider than the obstacle: it can only travel along it, so its
  // heading is straight at the far end after the first reflections.
  Map map;
  map.bounds = {{0, 0}, {300, 11}};
  MovingObstacleMotion motion(map, {{{150, 5.5}, 5}}, max_speed, max_speed, 1e9, Random(9));
  std::size_t visits_left = 0, visits_right = 0;
  bool at_left = false, at_right = false;
  for (std::size_t t = 0; t < 20'000; ++t) {
    motion.advance(tick);
    const double x = motion.centre(0).x;
    if (x < 20 && !at_left) ++visits_left;
    if (x > 280 && !at_right) ++visits_right;
    at_left = x < 20;
    at_right = x > 280;
  }
  CHECK(visits_left > 3);
  CHECK(visits_right > 3);
}

TEST_CASE("headings change at exponentially distributed times, uniformly", "[motion]") {
  // A map so large that the obstacles hardly ever reach a border: every change of step is a turn.
  Map map;
  map.bounds = {{0, 0}, {16'000, 16'000}};
  const std::vector<Square> starts(30, Square{{8'000, 8'000}, 5});
  MovingObstacleMotion motion(map, starts, min_speed, max_speed, mean_run_seconds, Random(10));
  constexpr std::size_t ticks = 20'000;
  constexpr int sectors = 8;
  std::vector<std::size_t> headings(sectors);
  std::vector<Point> previous(motion.size());
  std::size_t turns = 0;
  for (std::size_t t = 0; t < ticks; ++t) {
    motion.advance(tick);
    for (std::size_t i = 0; i < motion.size(); ++i) {
      const Point step = motion.displacement_last_tick(i);
      if (t > 0 && length({step.x - previous[i].x, step.y - previous[i].y}) > 1e-6) {
        ++turns;
        const double angle = std::atan2(step.y, step.x) + std::numbers::pi;
        ++headings[std::min(sectors - 1, static_cast<int>(angle / (2 * std::numbers::pi) * sectors))];
      }
      previous[i] = step;
    }
  }
  // A Poisson process of rate 1/s turns within a tick with probability 1 - e^-0.05.
  const double expected = 30.0 * (ticks - 1) * (1 - std::exp(-tick / mean_run_seconds));
  CHECK(turns > 0.95 * expected);
  CHECK(turns < 1.05 * expected);
  for (const std::size_t in_sector : headings) {
    CHECK(in_sector > 0.9 * turns / sectors);
    CHECK(in_sector < 1.1 * turns / sectors);
  }
}

TEST_CASE("moving obstacles roam the map and do not get stuck", "[motion]") {
  const Map map = bundled_map("office.rmap");
  Random placement_random(12);
  const std::vector<Square> starts =
      complete_starts(map, figure_positions("office-dynamic.moving.txt"), thirty_squares(map), placement_random);
  const auto paths = trajectories(map, starts, 13, 10'000);
  constexpr double cell = 50;  // the map is 16 x 12 cells
  std::set<std::pair<int, int>> all_cells;
  for (const auto& path : paths) {
    std::set<std::pair<int, int>> cells;
    for (const Point p : path) cells.insert({static_cast<int>(p.x / cell), static_cast<int>(p.y / cell)});
    CHECK(cells.size() >= 10);
    all_cells.insert(cells.begin(), cells.end());
  }
  CHECK(all_cells.size() >= 170);
}

TEST_CASE("the motion refuses starts in contact and bad parameters", "[motion]") {
  const Map map = walled_room();
  const Random random(1);
  CHECK_THROWS_AS(MovingObstacleMotion(map, {{{55, 50}, 5}}, 1, 2, 1, random), std::invalid_argument);  // on the wall
  CHECK_THROWS_AS(MovingObstacleMotion(map, {{{5, 50}, 5}}, 1, 2, 1, random), std::invalid_argument);   // on the border
  CHECK_THROWS_AS(MovingObstacleMotion(map, {{{30, 50}, 5}}, 2, 1, 1, random), std::invalid_argument);
  CHECK_THROWS_AS(MovingObstacleMotion(map, {{{30, 50}, 5}}, 1, 2, 0, random), std::invalid_argument);
  CHECK_NOTHROW(MovingObstacleMotion(map, {{{30, 50}, 5}}, 1, 2, 1, random));
}

TEST_CASE("start completion keeps free given squares and draws free ones", "[motion][starts]") {
  const Map map = bundled_map("800.rmap");
  const StartPlacement placement = thirty_squares(map);
  const std::vector<Square> given{{{693, 66}, 5}, {{55, 110}, 5}};
  Random random(14);
  const std::vector<Square> starts = complete_starts(map, given, placement, random);
  REQUIRE(starts.size() == 30);
  CHECK(starts[0].centre == given[0].centre);
  CHECK(starts[1].centre == given[1].centre);
  const Box robot = replan::experiments::footprint(placement.robot);
  for (const Square& square : starts) {
    CHECK(square.half_size == 5);
    CHECK_FALSE(touches_a_rectangle(footprint(square), map));
    CHECK(strictly_inside(footprint(square), map.bounds));
    CHECK_FALSE(
        replan::geometry::overlaps(replan::geometry::inflate(footprint(square), placement.robot_clearance), robot));
  }
  Random same(14);
  const std::vector<Square> again = complete_starts(map, given, placement, same);
  for (std::size_t i = 0; i < starts.size(); ++i) CHECK(again[i].centre == starts[i].centre);
}

TEST_CASE("start completion moves squares touching a wall off it, and refuses buried ones", "[motion][starts]") {
  const Map map = walled_room();
  StartPlacement placement{3, 5, {{20, 20}, 5}, 0, {}};
  Random random(15);
  // Flush against the wall's left face, and against the map's bottom border.
  const std::vector<Square> starts = complete_starts(map, {{{55, 50}, 5}, {{30, 95}, 5}}, placement, random);
  REQUIRE(starts.size() == 3);
  CHECK(starts[0].centre == Point{54.75, 50});
  CHECK(starts[1].centre == Point{30, 94.75});
  placement.count = 1;
  // (40, 30): clear of the robot; (30, 30) would touch its corner (25, 25), a contact.
  CHECK(complete_starts(map, {{{40, 30}, 5}, {{55, 50}, 5}}, placement, random).size() == 1);
  CHECK_THROWS_AS(complete_starts(map, {{{61, 50}, 5}}, placement, random), std::invalid_argument);
}

TEST_CASE("the figures' squares touching walls start just off them", "[motion][starts]") {
  const Map map = bundled_map("office.rmap");
  Random random(16);
  const std::vector<Square> figure = figure_positions("office-dynamic.moving.txt");
  const std::vector<Square> starts = complete_starts(map, figure, thirty_squares(map), random);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < figure.size(); ++i) {
    if (starts[i].centre == figure[i].centre) continue;
    ++moved;
    CHECK(length({starts[i].centre.x - figure[i].centre.x, starts[i].centre.y - figure[i].centre.y}) == 0.25);
  }
  CHECK(moved == 3);  // (141, 94), (730, 339) and (730, 378), as data/maps/README.md says
}
