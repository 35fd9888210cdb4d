#include "experiments/sim/world.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "experiments/sim/robot_motion.h"
#include "experiments/sim/square.h"
#include "geometry/maps/map_reader.h"

using namespace replan::experiments;
using namespace replan::geometry;

namespace {

bool same_box(const Box& a, const Box& b) {
  return a.min.x == b.min.x && a.min.y == b.min.y && a.max.x == b.max.x && a.max.y == b.max.y;
}

}  // namespace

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
