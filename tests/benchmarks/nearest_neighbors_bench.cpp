// Time per step of an RRT-like workload for each nearest-neighbour index: sample a point
// of the 800 x 600 map, find the nearest node, step 10 units towards the sample, insert
// the new node. An episode builds the index over the same tree of N nodes (an RRT grown
// from the map's centre; not timed) and times N/10 further steps, so the size stays
// about N; episodes repeat until some 2,000 steps are timed. The `step` column is the
// time per step.
//
// CGAL's kd-tree rebuilds itself on every step's query, O(N log N), so it times fewer
// steps (1,000 at N = 1,000, 100 beyond) to finish in seconds.
//
// Also the time per node of filling an index with such a tree, node by node or in bulk.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "geometry/nearest/logarithmic_nearest.h"
#include "geometry/nearest/nearest_neighbors.h"

using namespace replan::geometry;

namespace {

constexpr double step_length = 10;

void rrt_step(NearestNeighbors& index, std::vector<Point>& nodes, std::mt19937_64& random) {
  std::uniform_real_distribution<double> x(0, 800);
  std::uniform_real_distribution<double> y(0, 600);
  const Point sample{x(random), y(random)};
  const Point from = nodes[*index.nearest(sample)];
  const double dx = sample.x - from.x;
  const double dy = sample.y - from.y;
  const double length = std::hypot(dx, dy);
  const double fraction = length > step_length ? step_length / length : 1;
  const Point to{from.x + fraction * dx, from.y + fraction * dy};
  index.insert(nodes.size(), to);
  nodes.push_back(to);
}

// Grown once per size, with whichever index is fastest: all give the same tree.
const std::vector<Point>& grown_tree(std::size_t size) {
  static std::map<std::size_t, std::vector<Point>> trees;
  std::vector<Point>& nodes = trees[size];
  if (nodes.empty()) {
    LookupCounter counter;
    LogarithmicNearest index(counter);
    nodes.push_back({400, 300});
    index.insert(0, nodes.front());
    std::mt19937_64 random(1);
    while (nodes.size() < size) rrt_step(index, nodes, random);
  }
  return nodes;
}

void bm_rrt_step(benchmark::State& state, NearestNeighborsKind kind, std::int64_t steps) {
  const std::vector<Point>& tree = grown_tree(static_cast<std::size_t>(state.range(0)));
  std::mt19937_64 random(2);
  LookupCounter counter;
  std::vector<Point> nodes;
  std::unique_ptr<NearestNeighbors> index;  // outlives the loop body: freeing is not timed
  for (auto _ : state) {
    state.PauseTiming();
    index.reset();
    nodes = tree;
    index = make_nearest_neighbors(kind, counter);
    for (std::size_t id = 0; id < nodes.size(); ++id) index->insert(id, nodes[id]);
    state.ResumeTiming();
    for (std::int64_t step = 0; step < steps; ++step) rrt_step(*index, nodes, random);
  }
  state.counters["step"] = benchmark::Counter(static_cast<double>(steps * state.iterations()),
                                              benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Filling an empty index with a grown tree of N nodes and asking it once, as MP-RRT does
// for every tree it grafts or cuts out: one insertion per node, or one bulk insertion.
void bm_fill(benchmark::State& state, NearestNeighborsKind kind, bool bulk) {
  const std::vector<Point>& tree = grown_tree(static_cast<std::size_t>(state.range(0)));
  std::vector<IdentifiedPoint> items;
  for (std::size_t id = 0; id < tree.size(); ++id) items.push_back({id, tree[id]});
  LookupCounter counter;
  std::unique_ptr<NearestNeighbors> index;
  for (auto _ : state) {
    state.PauseTiming();
    index = make_nearest_neighbors(kind, counter);
    state.ResumeTiming();
    if (bulk) {
      index->insert_many(items);
    } else {
      for (const IdentifiedPoint& item : items) index->insert(item.id, item.point);
    }
    benchmark::DoNotOptimize(index->nearest({400, 300}));
  }
  state.counters["node"] = benchmark::Counter(static_cast<double>(tree.size() * state.iterations()),
                                              benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

[[maybe_unused]] const bool registered = [] {
  for (const bool bulk : {false, true}) {
    for (const std::int64_t size : {100, 1'000, 10'000}) {
      benchmark::RegisterBenchmark(bulk ? "fill/logarithmic/bulk" : "fill/logarithmic/single", bm_fill,
                                   NearestNeighborsKind::logarithmic, bulk)
          ->Arg(size)
          ->Unit(benchmark::kMicrosecond);
    }
  }
  for (const auto kind : {NearestNeighborsKind::brute_force, NearestNeighborsKind::kd_tree,
                          NearestNeighborsKind::logarithmic, NearestNeighborsKind::bucket_grid}) {
    for (const std::int64_t size : {250, 1'000, 10'000, 100'000}) {
      const bool rebuilds = kind == NearestNeighborsKind::kd_tree;
      const std::int64_t timed_steps = rebuilds ? std::max<std::int64_t>(100, 1'000'000 / size) : 2'000;
      const std::int64_t steps = std::min(size / 10, timed_steps);
      benchmark::RegisterBenchmark(("rrt_step/" + std::string(to_string(kind))).c_str(), bm_rrt_step, kind, steps)
          ->Arg(size)
          ->Iterations(std::max<std::int64_t>(1, timed_steps / steps))
          ->Unit(benchmark::kMillisecond);
    }
  }
  return true;
}();

}  // namespace
