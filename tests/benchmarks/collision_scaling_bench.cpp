// How the collision checker's costs grow with the world: per query against the number of
// static rectangles (generated city-like maps, 10^3 to 10^5 buildings) and per query and
// per tick against the number of moving obstacles (10 to 1,000, on map 1's 800 x 600 and
// on a map scaled to keep map 1's density of 30). Cells are 16 units, as on the thesis's
// maps. The linear scan over every moving obstacle is the structure they replaced.
// Run: replan_bench --benchmark_filter=Scaling; experiments/report/plots/collision-scaling.py
// turns its JSON output into the appendix's figure.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/collision/collision_checker.h"
#include "geometry/exact/segment_box.h"
#include "rrt_segments.h"

namespace {

using namespace replan::geometry;
using replan::benchmarks::rrt_segments;

constexpr double cell_size = 16;
constexpr double robot_half_size = 5;
constexpr double moving_half_size = 5;  // the scenarios' default

// A city: square lots of 40 units on a grid, each with one building of 10 to 30 units a
// side at a random place in its lot, so streets of at least 10 units run between them.
CollisionChecker city(std::size_t buildings) {
  constexpr double lot = 40;
  const auto lots_along = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(buildings))));
  const double side = lot * static_cast<double>(lots_along);
  CollisionChecker checker({{0, 0}, {side, side}}, robot_half_size, cell_size);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> size(10, 30), place(0, 1);
  for (std::size_t i = 0; i < buildings; ++i) {
    const double w = size(random), h = size(random);
    const double x = lot * static_cast<double>(i % lots_along) + place(random) * (lot - w);
    const double y = lot * static_cast<double>(i / lots_along) + place(random) * (lot - h);
    checker.add_static({static_cast<ObstacleId>(i), {{x, y}, {x + w, y + h}}, ObstacleKind::static_obstacle});
  }
  return checker;
}

void ScalingStaticIsFree(benchmark::State& state) {
  const CollisionChecker checker = city(static_cast<std::size_t>(state.range(0)));
  const auto segments = rrt_segments(checker.map_bounds());
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.is_free(segments[i++ % segments.size()]));
}
BENCHMARK(ScalingStaticIsFree)->Arg(1000)->Arg(3000)->Arg(10000)->Arg(30000)->Arg(100000);

void ScalingStaticFirstContact(benchmark::State& state) {
  const CollisionChecker checker = city(static_cast<std::size_t>(state.range(0)));
  const auto segments = rrt_segments(checker.map_bounds());
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.first_contact(segments[i++ % segments.size()]));
}
BENCHMARK(ScalingStaticFirstContact)->Arg(1000)->Arg(3000)->Arg(10000)->Arg(30000)->Arg(100000);

// `count` moving obstacles at uniform places, on map 1's size or (`scaled`) on a map
// grown to keep 30 obstacles per 800 x 600.
struct MovingWorld {
  MovingWorld(std::size_t count, bool scaled)
      : scale(scaled ? std::sqrt(static_cast<double>(count) / 30.0) : 1.0),
        checker({{0, 0}, {800 * scale, 600 * scale}}, robot_half_size, cell_size) {
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> x(0, 800 * scale), y(0, 600 * scale), step(-2, 2);
    for (std::size_t i = 0; i < count; ++i) {
      const Point centre{x(random), y(random)};
      footprints.push_back({{centre.x - moving_half_size, centre.y - moving_half_size},
                            {centre.x + moving_half_size, centre.y + moving_half_size}});
      steps.push_back({step(random), step(random)});
      checker.set_moving(static_cast<ObstacleId>(i), footprints.back());
    }
  }
  double scale;
  CollisionChecker checker;
  std::vector<Box> footprints;
  std::vector<Point> steps;  // a tick's displacement, about a robot's speed times a tick
};

void ScalingMovingIsFree(benchmark::State& state) {
  const MovingWorld world(static_cast<std::size_t>(state.range(0)), state.range(1) != 0);
  const auto segments = rrt_segments(world.checker.map_bounds());
  CollisionWork work;
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(world.checker.moving_obstacles().is_free(segments[i++ % segments.size()], work));
}

void ScalingMovingFirstContact(benchmark::State& state) {
  const MovingWorld world(static_cast<std::size_t>(state.range(0)), state.range(1) != 0);
  const auto segments = rrt_segments(world.checker.map_bounds());
  CollisionWork work;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.checker.moving_obstacles().first_contact(segments[i++ % segments.size()], work));
  }
}

// The structure replaced: every moving obstacle tested, as before.
void ScalingMovingLinearScanIsFree(benchmark::State& state) {
  const MovingWorld world(static_cast<std::size_t>(state.range(0)), state.range(1) != 0);
  const auto segments = rrt_segments(world.checker.map_bounds());
  const auto& boxes = world.checker.moving_obstacles().boxes();
  std::size_t i = 0;
  for (auto _ : state) {
    const Segment& s = segments[i++ % segments.size()];
    benchmark::DoNotOptimize(
        std::none_of(boxes.begin(), boxes.end(), [&s](const IndexedBox& b) { return do_intersect(s, b.box); }));
  }
}

// A tick's update: every obstacle moved once, as the simulation does.
void ScalingMovingTick(benchmark::State& state) {
  MovingWorld world(static_cast<std::size_t>(state.range(0)), state.range(1) != 0);
  double direction = 1;
  for (auto _ : state) {
    for (std::size_t i = 0; i < world.footprints.size(); ++i) {
      Box& b = world.footprints[i];
      const Point d{direction * world.steps[i].x, direction * world.steps[i].y};
      b = {{b.min.x + d.x, b.min.y + d.y}, {b.max.x + d.x, b.max.y + d.y}};
      world.checker.set_moving(static_cast<ObstacleId>(i), b);
    }
    direction = -direction;  // back and forth, so the obstacles stay where they were placed
  }
}

void moving_counts(benchmark::internal::Benchmark* family) {
  for (const int scaled : {0, 1}) {
    for (const int count : {10, 30, 100, 300, 1000}) family->Args({count, scaled});
  }
  family->ArgNames({"moving", "scaled"});
}
BENCHMARK(ScalingMovingIsFree)->Apply(moving_counts);
BENCHMARK(ScalingMovingFirstContact)->Apply(moving_counts);
BENCHMARK(ScalingMovingLinearScanIsFree)->Apply(moving_counts);
BENCHMARK(ScalingMovingTick)->Apply(moving_counts);

}  // namespace
