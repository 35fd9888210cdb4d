// Cost per call of the exact swept contact test on tick-sized motions: the robot's centre
// steps 7.5 units (half-size 5), a 10 x 10 obstacle moves 4 units, both in random
// directions from random points of an 800 x 600 map, the obstacle's centre within 20 units
// of the robot's, so about a third of the calls are contacts. The same cases split into
// misses and contacts, with the robot's step taking part of the tick, static obstacles
// with axis-aligned steps, and exact touches on integer coordinates, which the doubles
// cannot decide and leave to the rationals.
// Run: replan_bench --benchmark_filter=Swept
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/exact/swept_contact.h"

namespace {

using namespace replan::geometry;

constexpr double robot_half_size = 5;

struct Tick {
  Segment robot;
  MovingBox obstacle;
};

enum class Outcome { any, miss, contact };

Point heading(std::mt19937_64& random, double length) {
  const double angle = std::uniform_real_distribution<double>(0, 2 * std::numbers::pi)(random);
  return {length * std::cos(angle), length * std::sin(angle)};
}

std::vector<Tick> nearby_ticks(Outcome outcome) {
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> x(0, 800), y(0, 600), offset(-20, 20);
  std::vector<Tick> ticks;
  while (ticks.size() < 4096) {
    const Point a{x(random), y(random)};
    const Point step = heading(random, 7.5);
    const Point centre{a.x + offset(random), a.y + offset(random)};
    const Tick tick{{a, {a.x + step.x, a.y + step.y}},
                    {{{centre.x - 5, centre.y - 5}, {centre.x + 5, centre.y + 5}}, heading(random, 4)}};
    const bool contact = swept_contact(tick.robot, robot_half_size, tick.obstacle).has_value();
    if (outcome == Outcome::any || contact == (outcome == Outcome::contact)) ticks.push_back(tick);
  }
  return ticks;
}

void run(benchmark::State& state, const std::vector<Tick>& ticks, TickInterval during = {}) {
  std::size_t i = 0, contacts = 0;
  for (auto _ : state) {
    const Tick& tick = ticks[i++ % ticks.size()];
    const auto contact = swept_contact(tick.robot, robot_half_size, tick.obstacle, during);
    contacts += contact.has_value();
    benchmark::DoNotOptimize(contact);
  }
  state.counters["contact_share"] = static_cast<double>(contacts) / static_cast<double>(i);
}

void SweptContactNearby(benchmark::State& state) { run(state, nearby_ticks(Outcome::any)); }
BENCHMARK(SweptContactNearby);

void SweptContactNearbyMisses(benchmark::State& state) { run(state, nearby_ticks(Outcome::miss)); }
BENCHMARK(SweptContactNearbyMisses);

void SweptContactNearbyContacts(benchmark::State& state) { run(state, nearby_ticks(Outcome::contact)); }
BENCHMARK(SweptContactNearbyContacts);

// The robot's step takes the middle half of the tick, as a piece of a turning step does.
void SweptContactNearbyPartOfTick(benchmark::State& state) { run(state, nearby_ticks(Outcome::any), {0.25, 0.75}); }
BENCHMARK(SweptContactNearbyPartOfTick);

// Static obstacles and steps along an axis: one axis's relative velocity is exactly 0.
void SweptContactStaticAxisAligned(benchmark::State& state) {
  std::vector<Tick> ticks = nearby_ticks(Outcome::any);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    Tick& tick = ticks[i];
    tick.robot.target = i % 2 ? Point{tick.robot.source.x + 7.5, tick.robot.source.y}
                              : Point{tick.robot.source.x, tick.robot.source.y - 7.5};
    tick.obstacle.displacement = {0, 0};
  }
  run(state, ticks);
}
BENCHMARK(SweptContactStaticAxisAligned);

// Integer squares touching exactly (faces or corners, at the start, the end or mid-tick).
void SweptContactExactTouch(benchmark::State& state) {
  std::mt19937_64 random(7);
  std::uniform_int_distribution<int> coordinate(0, 800), gap(0, 3);
  std::vector<Tick> ticks;
  for (int i = 0; i < 4096; ++i) {
    const Point a{static_cast<double>(coordinate(random)), static_cast<double>(coordinate(random))};
    // The robot ends with its right face on the obstacle's left face; both move along y.
    const Point b{a.x + 8, a.y + gap(random)};
    ticks.push_back({{a, b}, {{{b.x + robot_half_size, b.y - 2}, {b.x + 15, b.y + 8}}, {0, gap(random) - 1.0}}});
  }
  run(state, ticks);
}
BENCHMARK(SweptContactExactTouch);

}  // namespace
