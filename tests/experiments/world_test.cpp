#include "experiments/sim/world.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "experiments/sim/robot_motion.h"
#include "experiments/sim/square.h"
#include "geometry/maps/map_reader.h"

using namespace replan::experiments;
using namespace replan::geometry;

namespace {

bool same_box(const Box& a, const Box& b) {
  return a.min.x == b.min.x && a.min.y == b.min.y && a.max.x == b.max.x && a.max.y == b.max.y;
}

// The definition of a tick's clearance read off every obstacle: the least Euclidean
// distance between the robot's square and each box, by the gaps along the two axes.
double clearance_over_every_obstacle(const World& world, const Map& map) {
  const double h = map.robot_half_size;
  const Point c = world.robot();
  const Box robot{{c.x - h, c.y - h}, {c.x + h, c.y + h}};
  std::vector<Box> boxes;
  for (const Obstacle& obstacle : map.obstacles) boxes.push_back(obstacle.box);
  for (std::size_t i = 0; i < world.moving_count(); ++i) boxes.push_back(world.moving_footprint(i));
  double least = std::numeric_limits<double>::infinity();
  for (const Box& box : boxes) {
    const double gap_x = std::max({box.min.x - robot.max.x, 0.0, robot.min.x - box.max.x});
    const double gap_y = std::max({box.min.y - robot.max.y, 0.0, robot.min.y - box.max.y});
    least = std::min(least, std::hypot(gap_x, gap_y));
  }
  return least;
}

// A random world whose coordinates are multiples of `quantum` (so that distances tie and
// squares touch), some obstacles hidden, and a start of the robot's that is anywhere:
// inside a box, touching one, midway between two, or at random.
Map random_world(std::mt19937_64& random, double quantum) {
  const Box sizes[] = {{{0, 0}, {64, 64}}, {{0, 0}, {800, 600}}, {{0, 0}, {100, 3000}}, {{-50, 20}, {30, 60}}};
  const std::size_t counts[] = {0, 1, 2, 12, 150, 600};
  Map map;
  map.bounds = sizes[random() % 4];
  map.robot_half_size = std::vector<double>{0, 0.5, 2, 8}[random() % 4];
  const double width = map.bounds.width(), height = map.bounds.height();
  const auto snap = [quantum](double v) { return std::round(v / quantum) * quantum; };
  std::uniform_real_distribution<double> unit(0, 1);
  const std::size_t count = counts[random() % 6];
  const double typical_size = std::sqrt(width * height / static_cast<double>(std::max<std::size_t>(count, 1)));
  for (std::size_t i = 0; i < count; ++i) {
    const double x = snap(map.bounds.min.x + unit(random) * width);
    const double y = snap(map.bounds.min.y + unit(random) * height);
    const double w = snap(unit(random) * typical_size), h = snap(unit(random) * typical_size);
    const auto kind = i % 3 == 0 ? ObstacleKind::hidden : ObstacleKind::static_obstacle;
    map.obstacles.push_back({static_cast<ObstacleId>(i), {{x, y}, {x + w, y + h}}, kind});
  }
  const double r = map.robot_half_size;
  Point start{snap(map.bounds.min.x + unit(random) * width), snap(map.bounds.min.y + unit(random) * height)};
  if (!map.obstacles.empty()) {
    const Box& a = map.obstacles[random() % count].box;
    const Box& b = map.obstacles[random() % count].box;
    switch (random() % 4) {
      case 0:
        start = {a.min.x - r, snap(a.min.y + unit(random) * a.height())};
        break;  // touching
      case 1:
        start = {(a.max.x + b.min.x) / 2, (a.max.y + b.min.y) / 2};
        break;  // midway
      case 2:
        start = {(a.min.x + a.max.x) / 2, a.max.y + r + quantum};
        break;  // a quantum off
      default:
        break;
    }
  }
  map.start = start;
  return map;
}

}  // namespace

// The world reads only the obstacles filed near the robot in its index; its clearance must
// still be, to the bit, the least over every obstacle, hidden and moving ones included.
TEST_CASE("the clearance is the least distance over every obstacle, ties and touching included", "[world][clearance]") {
  std::mt19937_64 random(2027);
  std::uniform_real_distribution<double> unit(0, 1);
  int touching = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double quantum = std::vector<double>{1, 0.5, 1.0 / 1024, 0x1p-40}[trial % 4];
    const Map map = random_world(random, quantum);
    Scenario scenario;
    scenario.environment = Environment::dynamic;
    scenario.moving.count = 3;
    scenario.moving.half_size = 1;
    std::vector<Square> moving;
    for (int i = 0; i < 3; ++i) {
      moving.push_back({{map.bounds.min.x + unit(random) * map.bounds.width(),
                         map.bounds.min.y + unit(random) * map.bounds.height()},
                        1});
    }
    std::optional<World> world;
    try {
      world.emplace(scenario, map, trial % 2 ? moving : std::vector<Square>{}, replan::Random::stream({7}));
    } catch (const std::invalid_argument&) {
      world.emplace(scenario, map, std::vector<Square>{}, replan::Random::stream({7}));  // a moving start collided
    }
    INFO("trial " << trial);
    double expected = clearance_over_every_obstacle(*world, map);
    CHECK(world->min_clearance() == expected);
    touching += expected == 0;
    for (int tick = 0; tick < 3; ++tick) {
      const Point to{map.bounds.min.x + unit(random) * map.bounds.width(),
                     map.bounds.min.y + unit(random) * map.bounds.height()};
      world->advance(drive({world->robot(), to}, 1e9));
      expected = std::min(expected, clearance_over_every_obstacle(*world, map));
      CHECK(world->min_clearance() == expected);
    }
  }
  CHECK(touching > 20);
}

// A planner stalled by an overrun in wall-clock mode skips ticks; when it is next called
// it must see every obstacle that appeared and where each moving one went meanwhile.
TEST_CASE("changes pile up until the planner has seen them", "[world]") {
  Scenario scenario;
  scenario.environment = Environment::partially_known;
  scenario.sensor_range = 20;
  scenario.moving.count = 1;
  scenario.moving.half_size = 2;
  const auto map =
      replan::geometry::read_map(std::filesystem::path(REPLAN_SOURCE_DIR) / "tests/data/worlds/corridor.rmap");
  World world(scenario, map, {Square{{20, 10}, 2}}, replan::Random::stream({7}));
  const auto footprint = [&world] {
    return replan::experiments::footprint(Square{world.moving_centre(0), world.moving_half_size()});
  };
  const Box seen_last = footprint();
  world.forget_changes();

  // The robot drives from x = 5 to x = 45 in four ticks: the hidden block [50, 55] x
  // [0, 20] comes within 20 of it (10 in x, 10 in y) on the way.
  for (int tick = 0; tick < 4; ++tick) {
    const Point here = world.robot();
    world.advance(drive({here, {here.x + 10, here.y}}, 10));
  }
  const auto& changes = world.changes();
  REQUIRE(changes.moved.size() == 1);
  CHECK(changes.moved[0].id == world.moving_id(0));
  CHECK(same_box(changes.moved[0].before, seen_last));
  CHECK(same_box(changes.moved[0].after, footprint()));
  REQUIRE(changes.appeared.size() == 1);
  CHECK(changes.appeared[0].box.min.x == 50);

  world.forget_changes();
  const Box before_tick = footprint();
  world.advance(drive({world.robot()}, 10));
  REQUIRE(world.changes().moved.size() == 1);
  CHECK(same_box(world.changes().moved[0].before, before_tick));
  CHECK(world.changes().appeared.empty());
}

// moving.speed_scale multiplies both fractions of the robot's speed: with the fractions
// equal, every obstacle runs at fraction x scale x robot speed, in the heading it would
// have had unscaled (the same stream draws it).
TEST_CASE("the obstacles' speed scale multiplies their speed, not their headings", "[world]") {
  const auto map =
      replan::geometry::read_map(std::filesystem::path(REPLAN_SOURCE_DIR) / "tests/data/worlds/corridor.rmap");
  const auto displacement = [&map](double scale) {
    Scenario scenario;
    scenario.environment = Environment::dynamic;
    scenario.robot_speed = 100;
    scenario.moving.count = 1;
    scenario.moving.half_size = 2;
    scenario.moving.min_speed_fraction = 0.1;
    scenario.moving.max_speed_fraction = 0.1;
    scenario.moving.mean_run_seconds = 1e6;  // no turn within the tick
    scenario.moving.speed_scale = scale;
    World world(scenario, map, {Square{{20, 10}, 2}}, replan::Random::stream({7}));
    world.advance(drive({world.robot()}, 10));
    return world.moving_displacement_last_tick(0);
  };
  const Point unscaled = displacement(1);
  const Point tripled = displacement(3);
  // 0.1 x 100 units/s for a 0.05 s tick, then three times that.
  CHECK(std::hypot(unscaled.x, unscaled.y) == Approx(0.5));
  CHECK(std::hypot(tripled.x, tripled.y) == Approx(1.5));
  CHECK(tripled.x == Approx(3 * unscaled.x));
  CHECK(tripled.y == Approx(3 * unscaled.y));
}
