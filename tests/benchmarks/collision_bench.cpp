// Segment queries on the thesis's map 2 (~1600 rectangles): the certified grid index
// against a loop over every rectangle with CGAL's predicate (the naive exact answer) and
// against the same grid with a plain floating-point test on its candidates (the price of
// certification). Run: replan_bench --benchmark_filter=Segment
#include <benchmark/benchmark.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <vector>

#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "rrt_segments.h"
#include "support/floating_slab_test.h"

namespace {

using namespace replan::geometry;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

const Map& map_2() {
  static const Map map = read_map(REPLAN_SOURCE_DIR "/data/maps/800.rmap");
  return map;
}

// RRT-sized motions on map 2.
std::vector<Segment> rrt_segments() { return replan::benchmarks::rrt_segments({{0, 0}, {800, 600}}); }

void SegmentLoopOverAllRectanglesCgal(benchmark::State& state) {
  const auto segments = rrt_segments();
  const CollisionChecker checker = make_collision_checker(map_2(), HiddenObstacles::included);
  std::vector<Epick::Iso_rectangle_2> rectangles;
  for (const auto& b : checker.static_obstacles().boxes())
    rectangles.emplace_back(b.box.min.x, b.box.min.y, b.box.max.x, b.box.max.y);
  std::size_t i = 0;
  for (auto _ : state) {
    const Segment& s = segments[i++ % segments.size()];
    const Epick::Segment_2 segment({s.source.x, s.source.y}, {s.target.x, s.target.y});
    bool hit = false;
    for (const auto& r : rectangles) {
      if (CGAL::do_intersect(segment, r)) {
        hit = true;
        break;
      }
    }
    benchmark::DoNotOptimize(hit);
  }
}
BENCHMARK(SegmentLoopOverAllRectanglesCgal);

void SegmentGridCertified(benchmark::State& state) {
  const auto segments = rrt_segments();
  const CollisionChecker checker =
      make_collision_checker(map_2(), HiddenObstacles::included, static_cast<double>(state.range(0)));
  CollisionWork work;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(checker.static_obstacles().is_free(segments[i++ % segments.size()], work));
  }
}
BENCHMARK(SegmentGridCertified)->Arg(8)->Arg(16)->Arg(32)->Arg(64);

void SegmentGridFloatingPoint(benchmark::State& state) {
  const auto segments = rrt_segments();
  const CollisionChecker checker =
      make_collision_checker(map_2(), HiddenObstacles::included, static_cast<double>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const Segment& s = segments[i++ % segments.size()];
    benchmark::DoNotOptimize(checker.static_obstacles().visit_candidates(
        s, [&s](const IndexedBox& candidate) { return replan::testing::floating_slab_test(s, candidate.box); }));
  }
}
BENCHMARK(SegmentGridFloatingPoint)->Arg(8)->Arg(16)->Arg(32)->Arg(64);

void SegmentFirstContactCertified(benchmark::State& state) {
  const auto segments = rrt_segments();
  const CollisionChecker checker = make_collision_checker(map_2(), HiddenObstacles::included);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.first_contact(segments[i++ % segments.size()]));
}
BENCHMARK(SegmentFirstContactCertified);

}  // namespace
