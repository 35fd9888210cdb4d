#include "experiments/scenario/free_space_connectivity.h"

#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "geometry/base/random.h"

namespace {

using replan::Random;
using replan::experiments::free_space_connects;
using namespace replan::geometry;

Map room_with(double size, double robot_half_size, const std::vector<Box>& boxes) {
  Map map;
  map.bounds = {{0, 0}, {size, size}};
  map.robot_half_size = robot_half_size;
  for (const Box& box : boxes) {
    map.obstacles.push_back({static_cast<ObstacleId>(map.obstacles.size()), box, ObstacleKind::static_obstacle});
  }
  return map;
}

// The oracle for maps whose inflated sides all lie on whole numbers: every piece of the
// arrangement holds a point of the half-unit lattice, and lattice neighbours lie in the
// same piece or in neighbouring ones, so a breadth-first search over the lattice, testing
// each point against the closed boxes and the open room directly, decides connectivity.
bool lattice_connects(const Map& map, Point from, Point to) {
  const double r = map.robot_half_size;
  const auto free = [&](Point p) {
    if (!(map.bounds.min.x + r < p.x && p.x < map.bounds.max.x - r && map.bounds.min.y + r < p.y &&
          p.y < map.bounds.max.y - r)) {
      return false;
    }
    for (const auto& obstacle : map.obstacles) {
      const Box& b = obstacle.box;
      if (b.min.x - r <= p.x && p.x <= b.max.x + r && b.min.y - r <= p.y && p.y <= b.max.y + r) return false;
    }
    return true;
  };
  if (!free(from) || !free(to)) return false;
  const int steps = static_cast<int>(2 * map.bounds.max.x);
  std::vector<bool> seen(static_cast<std::size_t>((steps + 1) * (steps + 1)), false);
  const auto index = [steps](int i, int j) { return static_cast<std::size_t>(j * (steps + 1) + i); };
  std::vector<std::pair<int, int>> frontier{{static_cast<int>(2 * from.x), static_cast<int>(2 * from.y)}};
  seen[index(frontier[0].first, frontier[0].second)] = true;
  while (!frontier.empty()) {
    const auto [i, j] = frontier.back();
    frontier.pop_back();
    if (i == static_cast<int>(2 * to.x) && j == static_cast<int>(2 * to.y)) return true;
    for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
      const int ni = i + di, nj = j + dj;
      if (ni < 0 || nj < 0 || ni > steps || nj > steps || seen[index(ni, nj)]) continue;
      if (!free({ni / 2.0, nj / 2.0})) continue;
      seen[index(ni, nj)] = true;
      frontier.push_back({ni, nj});
    }
  }
  return false;
}

}  // namespace

TEST_CASE("free space: hand-worked walls, gaps and touching corners", "[scenario][connectivity]") {
  const Point left{1, 1}, right{9, 9};
  CHECK(free_space_connects(room_with(10, 0, {}), left, right));
  // A wall across the room, ending on its open edge: closed.
  CHECK_FALSE(free_space_connects(room_with(10, 0, {{{5, 0}, {6, 10}}}), left, right));
  // The same wall a little short of the top edge: the passage above it is open.
  CHECK(free_space_connects(room_with(10, 0, {{{5, 0}, {6, 9.75}}}), left, right));
  // ...but not for a robot of half-size 0.125, which needs 0.25 between wall and edge.
  CHECK_FALSE(free_space_connects(room_with(10, 0.125, {{{5, 0}, {6, 9.75}}}), left, right));
  // Two blocks meeting at the corner (5, 5): the line x = 5 is blocked throughout.
  CHECK_FALSE(free_space_connects(room_with(10, 0, {{{4, 0}, {5, 5}}, {{5, 5}, {6, 10}}}), left, right));
  // Moved apart by a sliver: the gap between them joins the two sides.
  CHECK(free_space_connects(room_with(10, 0, {{{4, 0}, {5, 5}}, {{5.001, 5}, {6, 10}}}), left, right));
  // A wall of zero width still blocks: the rectangles are closed.
  CHECK_FALSE(free_space_connects(room_with(10, 0, {{{5, 0}, {5, 10}}}), left, right));
  // A goal boxed in on four sides.
  CHECK_FALSE(free_space_connects(
      room_with(10, 0, {{{7, 7}, {10, 8}}, {{7, 7}, {8, 10}}, {{7, 9.5}, {10, 10}}, {{9.5, 7}, {10, 10}}}), left,
      {9, 9}));
  // A blocked end answers false.
  CHECK_FALSE(free_space_connects(room_with(10, 0, {{{0, 0}, {2, 2}}}), left, right));
  CHECK_FALSE(free_space_connects(room_with(10, 0, {}), {0, 5}, right));
}

TEST_CASE("free space agrees with a search over the half-unit lattice on random maps", "[scenario][connectivity]") {
  Random random = Random::stream({17, 4});
  int connected = 0, separated = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double size = 12;
    const double robot = static_cast<double>(random.below(2));
    std::vector<Box> boxes;
    const auto count = 2 + random.below(10);
    for (std::uint64_t i = 0; i < count; ++i) {
      const auto x = static_cast<double>(random.below(12)), y = static_cast<double>(random.below(12));
      const auto w = static_cast<double>(random.below(6)), h = static_cast<double>(random.below(6));
      boxes.push_back({{x, y}, {std::min(x + w, size), std::min(y + h, size)}});
    }
    const Map map = room_with(size, robot, boxes);
    for (int pair = 0; pair < 5; ++pair) {
      const Point from{static_cast<double>(1 + random.below(21)) / 2, static_cast<double>(1 + random.below(21)) / 2};
      const Point to{static_cast<double>(1 + random.below(21)) / 2, static_cast<double>(1 + random.below(21)) / 2};
      const bool expected = lattice_connects(map, from, to);
      INFO("trial " << trial << " from (" << from.x << ", " << from.y << ") to (" << to.x << ", " << to.y << ")");
      CHECK(free_space_connects(map, from, to) == expected);
      ++(expected ? connected : separated);
    }
  }
  // Both answers occur often enough for the comparison to mean something.
  CHECK(connected > 200);
  CHECK(separated > 200);
}
