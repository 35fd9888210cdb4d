#include "planners/rrtx/rrtx.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "planners/core/budget.h"
#include "support/exact_oracle.h"
#include "support/fixed_problem.h"
#include "support/test_files.h"

using namespace replan::geometry;
using namespace replan::planners;
using replan::test_support::source;

namespace {

constexpr double infinite = std::numeric_limits<double>::infinity();

// Dijkstra from the goal over the graph's free edges, their lengths recomputed from the
// points: the shortest-path costs the cascade must have settled on.
std::vector<double> dijkstra_costs(const RrtxGraph& graph) {
  std::vector<std::vector<std::pair<std::size_t, double>>> adjacent(graph.size());
  for (const RrtxGraph::Edge& edge : graph.edges()) {
    if (edge.blocked) continue;
    const double length =
        std::hypot(graph.point(edge.b).x - graph.point(edge.a).x, graph.point(edge.b).y - graph.point(edge.a).y);
    adjacent[edge.a].emplace_back(edge.b, length);
    adjacent[edge.b].emplace_back(edge.a, length);
  }
  std::vector<double> cost(graph.size(), infinite);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[graph.goal()] = 0;
  open.push({0, graph.goal()});
  while (!open.empty()) {
    const auto [at_cost, at] = open.top();
    open.pop();
    if (at_cost > cost[at]) continue;
    for (const auto& [next, length] : adjacent[at]) {
      if (at_cost + length < cost[next]) {
        cost[next] = at_cost + length;
        open.push({cost[next], next});
      }
    }
  }
  return cost;
}

// Every node's g and lmc against Dijkstra's cost, exactly; returns how many differ.
int differing_costs(const RrtxGraph& graph) {
  const std::vector<double> truth = dijkstra_costs(graph);
  int differing = 0;
  for (std::size_t node = 0; node < graph.size(); ++node) {
    if (graph.cost_to_goal(node) != truth[node] || graph.lookahead(node) != truth[node]) ++differing;
  }
  return differing;
}

// A graph of 600 nodes on map 1, the robot held at the start; the map and known world are
// the caller's.
struct Grown {
  Map map = read_map(source("data/maps/office.rmap"));
  CollisionChecker known = make_collision_checker(map, HiddenObstacles::included);
  LookupCounter lookups;
  std::unique_ptr<Rrtx> rrtx;

  explicit Grown(int seed) {
    rrtx = replan::testing::planner_as<Rrtx>(replan::testing::make_planner(
        rrtx_description(), lookups, static_cast<std::uint64_t>(seed), {{"max_nodes", 600}}));
    const WorldChanges none;
    while (!rrtx->graph() || rrtx->graph()->size() < 600) plan(none);
  }
  void plan(const WorldChanges& changes, double work = 2000) {
    rrtx->plan({*map.start, *map.goal, known, changes, 0}, Budget::of_work(work, known, lookups));
  }
  // A static square of half-side `half` around `centre` appears in the map and the known
  // world; returns the change to tell the planner.
  WorldChanges add_block(Point centre, double half) {
    const Obstacle block{static_cast<ObstacleId>(map.obstacles.size()),
                         Box{{centre.x - half, centre.y - half}, {centre.x + half, centre.y + half}}};
    map.obstacles.push_back(block);
    known.add_static(block);
    WorldChanges appeared;
    appeared.appeared.push_back(block);
    return appeared;
  }
  // The edges whose mark differs from the rational oracle's answer on the map.
  int wrongly_marked() const {
    const replan::testing::ExactWorld oracle(map, true);
    int wrong = 0;
    for (const RrtxGraph::Edge& edge : graph().edges()) {
      wrong += edge.blocked == oracle.is_free({graph().point(edge.a), graph().point(edge.b)});
    }
    return wrong;
  }
  const RrtxGraph& graph() const { return *rrtx->graph(); }
};

}  // namespace

TEST_CASE("RRTX's costs after an obstacle appears equal Dijkstra's from scratch over the same graph", "[rrtx]") {
  for (int seed = 0; seed < 5; ++seed) {
    INFO("seed " << seed);
    Grown grown(seed);
    REQUIRE(differing_costs(grown.graph()) == 0);
    const std::vector<double> before = dijkstra_costs(grown.graph());
    // A 40 x 40 block on the robot's path, a third of the way along it.
    const Path& path = grown.rrtx->path();
    REQUIRE(path.size() > 3);
    grown.plan(grown.add_block(path.waypoints()[path.size() / 3], 20));
    const RrtxGraph& graph = grown.graph();
    REQUIRE(graph.settled());
    // The graph the cascade ran on is the true one: each edge blocked exactly when the
    // rational oracle finds it so.
    CHECK(grown.wrongly_marked() == 0);
    // The obstacle cut the tree: some costs rose.
    int risen = 0;
    const std::vector<double> after = dijkstra_costs(graph);
    for (std::size_t node = 0; node < before.size(); ++node) risen += after[node] > before[node];
    CHECK(risen > 0);
    CHECK(differing_costs(graph) == 0);
  }
}

TEST_CASE("RRTX's repair spread over ticks by a small budget ends where an unbounded one does", "[rrtx]") {
  for (int seed = 0; seed < 3; ++seed) {
    INFO("seed " << seed);
    Grown grown(seed);
    const WorldChanges appeared = grown.add_block(grown.rrtx->path().waypoints()[grown.rrtx->path().size() / 2], 30);
    const std::uint64_t work_before = grown.known.collision_checks() + grown.lookups.lookups;
    grown.plan(appeared, 5);
    // The tick's last step and the robot's leg may go past five units, not the repair.
    CHECK(grown.known.collision_checks() + grown.lookups.lookups - work_before <= 5 + 20);
    // Five units cannot check every edge the block meets: some are left for later ticks.
    CHECK(grown.wrongly_marked() > 0);
    for (int tick = 0; tick < 400; ++tick) grown.plan({}, 5);
    CHECK(grown.wrongly_marked() == 0);
    REQUIRE(grown.graph().settled());
    CHECK(differing_costs(grown.graph()) == 0);
  }
}

TEST_CASE("RRTX's costs equal Dijkstra's while an obstacle moves across the graph and vanishes", "[rrtx]") {
  for (int seed = 0; seed < 3; ++seed) {
    INFO("seed " << seed);
    Grown grown(seed);
    const ObstacleId id = static_cast<ObstacleId>(grown.map.obstacles.size());
    const Point centre = grown.rrtx->path().waypoints()[grown.rrtx->path().size() / 2];
    Box place{{centre.x - 10, centre.y - 10}, {centre.x + 10, centre.y + 10}};
    grown.known.set_moving(id, place);
    WorldChanges appeared;
    appeared.moved.push_back({id, place, place});
    grown.plan(appeared);
    int rose_or_fell = 0;
    std::vector<double> last = dijkstra_costs(grown.graph());
    for (int step = 0; step < 8; ++step) {
      INFO("step " << step);
      const Box next{{place.min.x + 7, place.min.y + 3}, {place.max.x + 7, place.max.y + 3}};
      grown.known.set_moving(id, next);
      WorldChanges moved;
      moved.moved.push_back({id, place, next});
      place = next;
      grown.plan(moved);
      REQUIRE(grown.graph().settled());
      CHECK(differing_costs(grown.graph()) == 0);
      const std::vector<double> now = dijkstra_costs(grown.graph());
      rose_or_fell += now != last;
      last = now;
    }
    // It vanishes: moved out of the map, where it meets no edge.
    grown.known.remove_moving(id);
    WorldChanges vanished;
    vanished.moved.push_back({id, place, Box{{-100, -100}, {-90, -90}}});
    grown.plan(vanished);
    REQUIRE(grown.graph().settled());
    CHECK(differing_costs(grown.graph()) == 0);
    int wrongly_marked = 0;
    for (const RrtxGraph::Edge& edge : grown.graph().edges()) {
      wrongly_marked +=
          edge.blocked != !grown.known.is_free(Segment{grown.graph().point(edge.a), grown.graph().point(edge.b)});
    }
    CHECK(wrongly_marked == 0);
    CHECK(rose_or_fell > 0);
  }
}
