#include "experiments/sim/moving_obstacle_starts.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "experiments/sim/true_world_checkers.h"
#include "geometry/base/number_text.h"
#include "geometry/exact/box_ops.h"

namespace replan::experiments {

namespace {

using geometry::CollisionChecker;
using geometry::ObstacleScope;
using geometry::Point;

constexpr double lattice_step = 0.25;
// Rejection sampling needs few draws on the thesis's maps (most of each map is free); this
// bound only turns a map without room into an error instead of a hang.
constexpr int max_draws_per_square = 1'000'000;

// The search for a free centre stops this many lattice steps (64 units) away: a figure's
// square is misplaced by at most its half-size (10 in the thesis's figures), and the
// offsets to try grow with the square of this.
constexpr int max_search_steps = 256;

struct LatticeOffset {
  int dx = 0;
  int dy = 0;
  int squared_length() const { return dx * dx + dy * dy; }
};

// Offsets within `radius` steps, nearest first; ties in a fixed order so that the choice
// does not depend on the sort's implementation.
std::vector<LatticeOffset> offsets_nearest_first(int radius) {
  std::vector<LatticeOffset> offsets;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      if (dx * dx + dy * dy <= radius * radius) offsets.push_back({dx, dy});
    }
  }
  std::sort(offsets.begin(), offsets.end(), [](const LatticeOffset& a, const LatticeOffset& b) {
    if (a.squared_length() != b.squared_length()) return a.squared_length() < b.squared_length();
    return a.dy != b.dy ? a.dy < b.dy : a.dx < b.dx;
  });
  return offsets;
}

std::optional<Point> nearest_free_centre(const CollisionChecker& checker, const Square& square) {
  if (checker.is_free(square.centre, ObstacleScope::static_only)) return square.centre;
  // min before the conversion: a half-size of 1e9 steps is beyond int.
  const int radius = static_cast<int>(std::min(std::floor(square.half_size / lattice_step), double{max_search_steps}));
  for (const LatticeOffset& offset : offsets_nearest_first(radius)) {
    const Point centre{square.centre.x + offset.dx * lattice_step, square.centre.y + offset.dy * lattice_step};
    if (checker.is_free(centre, ObstacleScope::static_only)) return centre;
  }
  return std::nullopt;
}

Square random_free_square(const CollisionChecker& checker, const StartPlacement& placement, Random& random) {
  const geometry::Box& room = checker.free_bounds();
  const geometry::Box robot = footprint(placement.robot);
  for (int draw = 0; draw < max_draws_per_square; ++draw) {
    const Square square{{random.uniform(room.min.x, room.max.x), random.uniform(room.min.y, room.max.y)},
                        placement.half_size};
    if (checker.is_free(square.centre, ObstacleScope::static_only) &&
        !geometry::overlaps(geometry::inflate(footprint(square), placement.robot_clearance), robot)) {
      return square;
    }
  }
  throw std::runtime_error("moving obstacles: found no free place for a square of half-size " +
                           std::to_string(placement.half_size));
}

}  // namespace

std::vector<Square> complete_starts(const geometry::Map& world, std::vector<Square> given,
                                    const StartPlacement& placement, Random& random) {
  TrueWorldCheckers checkers(world);
  if (given.size() > placement.count) given.resize(placement.count);
  const geometry::Box robot = footprint(placement.robot);
  for (std::size_t i = 0; i < given.size(); ++i) {
    const std::string where = i < placement.given_origins.size() ? placement.given_origins[i] + ": " : "";
    const std::string which = where + "moving obstacle " + std::to_string(i) + " at (" +
                              number_text(given[i].centre.x) + ", " + number_text(given[i].centre.y) +
                              ") with half-size " + number_text(given[i].half_size);
    const std::optional<Point> centre = nearest_free_centre(checkers.for_half_size(given[i].half_size), given[i]);
    if (!centre) throw std::invalid_argument(which + " lies inside an obstacle or outside the map");
    given[i].centre = *centre;
    if (geometry::overlaps(footprint(given[i]), robot)) {
      throw std::invalid_argument(which + " starts on the robot, which starts at (" +
                                  number_text(placement.robot.centre.x) + ", " + number_text(placement.robot.centre.y) +
                                  ")");
    }
  }
  const CollisionChecker& drawn_checker = checkers.for_half_size(placement.half_size);
  while (given.size() < placement.count) given.push_back(random_free_square(drawn_checker, placement, random));
  return given;
}

}  // namespace replan::experiments
