#include "planners/mprrt/mprrt.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <set>
#include <utility>

#include "experiments/sim/simulation.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "planners/mprrt/forest.h"
#include "support/dynamic_office.h"
#include "support/fixed_problem.h"
#include "support/planner_harness.h"
#include "support/test_files.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;

using replan::test_support::source;

namespace {

replan::geometry::Map office() { return replan::geometry::read_map(source("data/maps/office.rmap")); }

std::unique_ptr<MpRrt> make_mprrt(const PlannerDescription& description, LookupCounter& lookups, std::uint64_t seed,
                                  const ParameterValues& overrides = {}) {
  return replan::testing::planner_as<MpRrt>(
      replan::planners::make_planner(description, Random(seed), lookups, overrides));
}

// A chain of `size` nodes going right from (0, 0), one unit apart.
RrtTree chain(std::size_t size, LookupCounter& lookups) {
  RrtTree tree({0, 0}, NearestNeighborsKind::brute_force, lookups);
  for (std::size_t node = 1; node < size; ++node) tree.add({static_cast<double>(node), 0}, node - 1);
  return tree;
}

using Edge = std::pair<std::pair<double, double>, std::pair<double, double>>;

// Edges without their direction: grafting and merging may re-root a piece.
std::set<Edge> undirected(const std::vector<Segment>& segments) {
  std::set<Edge> edges;
  for (const Segment& segment : segments) {
    std::pair<double, double> a{segment.source.x, segment.source.y};
    std::pair<double, double> b{segment.target.x, segment.target.y};
    if (b < a) std::swap(a, b);
    edges.insert({a, b});
  }
  return edges;
}

bool all_free(const std::vector<Segment>& segments, const CollisionChecker& known) {
  return std::all_of(segments.begin(), segments.end(), [&known](const Segment& s) { return known.is_free(s); });
}

Box square(Point centre, double half_size) {
  return {{centre.x - half_size, centre.y - half_size}, {centre.x + half_size, centre.y + half_size}};
}

// Squares drifting in straight lines and bouncing off the map's bounds, passing through
// walls: enough to cut the trees everywhere, tick after tick.
class Drifters {
 public:
  Drifters(std::size_t count, ObstacleId first_id, const Box& bounds, Random& random) : first_id_(first_id) {
    for (std::size_t i = 0; i < count; ++i) {
      const double angle = random.uniform(0, 2 * std::numbers::pi);
      const double speed = random.uniform(1, 4);
      centres_.push_back(
          {random.uniform(bounds.min.x + 10, bounds.max.x - 10), random.uniform(bounds.min.y + 10, bounds.max.y - 10)});
      velocities_.push_back({speed * std::cos(angle), speed * std::sin(angle)});
    }
  }

  // Moves every square, avoiding the robot, and reports the moves in `changes`.
  void advance(const Box& bounds, Point robot, CollisionChecker& known, WorldChanges& changes) {
    changes = {};
    for (std::size_t i = 0; i < centres_.size(); ++i) {
      const Box before = square(centres_[i], half_size);
      Point next{centres_[i].x + velocities_[i].x, centres_[i].y + velocities_[i].y};
      if (next.x < bounds.min.x + 10 || next.x > bounds.max.x - 10) velocities_[i].x = -velocities_[i].x;
      if (next.y < bounds.min.y + 10 || next.y > bounds.max.y - 10) velocities_[i].y = -velocities_[i].y;
      next = {centres_[i].x + velocities_[i].x, centres_[i].y + velocities_[i].y};
      if (std::abs(next.x - robot.x) < 20 && std::abs(next.y - robot.y) < 20) next = centres_[i];
      centres_[i] = next;
      const auto id = static_cast<ObstacleId>(first_id_ + i);
      known.set_moving(id, square(next, half_size));
      changes.moved.push_back({id, before, square(next, half_size)});
    }
  }

 private:
  static constexpr double half_size = 5;
  ObstacleId first_id_;
  std::vector<Point> centres_;
  std::vector<Point> velocities_;
};

}  // namespace

TEST_CASE("the forest drops small trees and replaces its oldest when full", "[mprrt]") {
  LookupCounter lookups;
  Forest forest(2, 3, lookups);
  forest.add(chain(2, lookups));
  CHECK(forest.empty());
  forest.add(chain(3, lookups));
  forest.add(chain(4, lookups));
  forest.add(chain(5, lookups));
  REQUIRE(forest.size() == 2);
  CHECK(forest.tree(0).size() == 4);
  CHECK(forest.tree(1).size() == 5);
  // Saving copies a subtree out: from node 2 of a 6-chain, nodes 2 to 5.
  const RrtTree six = chain(6, lookups);
  forest.save(six, 4);  // two nodes: too small
  CHECK(forest.tree(1).size() == 5);
  forest.save(six, 2);
  CHECK(forest.tree(1).size() == 4);
  CHECK(forest.tree(1).point(forest.tree(1).root()) == Point{2, 0});
  CHECK(forest.take(0).size() == 5);
  CHECK(forest.size() == 1);
}

TEST_CASE("grafting copies a subtree below a node with its edges", "[mprrt]") {
  LookupCounter lookups;
  const RrtTree source = chain(4, lookups);
  RrtTree target({10, 10}, NearestNeighborsKind::logarithmic, lookups);
  const std::size_t attach = target.add({1, 0}, target.root());
  const std::vector<GraftedNode> grafted = target.graft(attach, source, 1);
  CHECK(target.size() == 4);
  REQUIRE(grafted.size() == 3);
  CHECK(grafted[0].source == 1);
  CHECK(grafted[0].target == attach);
  CHECK(grafted[2].source == 3);
  CHECK(target.point(grafted[2].target) == Point{3, 0});
  CHECK(target.parent(grafted[2].target) == grafted[1].target);
  CHECK(target.parent(grafted[1].target) == attach);
}

TEST_CASE("MP-RRT's forest stays bounded, of large trees, all free", "[mprrt]") {
  const replan::geometry::Map map = office();
  for (const auto& [description, forest_size] : {std::pair{replan::planners::mprrt_adv_description(), 25.0},
                                                 std::pair{replan::planners::mprrt_noadv_description(), 25.0},
                                                 std::pair{replan::planners::mprrt_noadv_description(), 3.0}}) {
    INFO(description.name << ", forest of " << forest_size);
    CollisionChecker known = replan::geometry::make_collision_checker(map, replan::geometry::HiddenObstacles::included);
    LookupCounter lookups;
    const auto planner = make_mprrt(description, lookups, 7, {{"forest_size", forest_size}});
    Random world_random(11);
    Drifters drifters(60, static_cast<ObstacleId>(map.obstacles.size()), map.bounds, world_random);
    WorldChanges changes;
    Point robot = *map.start;
    std::size_t largest_forest = 0;
    for (int tick = 0; tick < 200 && robot != *map.goal; ++tick) {
      planner->plan({robot, *map.goal, known, changes, 0}, Budget::of_work(2000, known, lookups));
      const Forest& forest = planner->forest();
      REQUIRE(forest.size() <= static_cast<std::size_t>(forest_size));
      largest_forest = std::max(largest_forest, forest.size());
      std::vector<Segment> forest_edges;
      for (std::size_t i = 0; i < forest.size(); ++i) {
        CHECK(forest.tree(i).size() >= 5);
        forest.tree(i).append_edges(forest_edges);
      }
      CHECK(all_free(forest_edges, known));
      CHECK(planner->path().is_free(known));
      if (planner->may_advance()) robot = planner->advance_robot(7.5).back();
      drifters.advance(map.bounds, robot, known, changes);
    }
    // The forest was used, and filled up where it is small.
    CHECK(largest_forest >= 3);
  }
}

TEST_CASE("MP-RRT reconnects a subtree cut off by obstacles that then move away", "[mprrt]") {
  const replan::geometry::Map map = office();
  CollisionChecker known = replan::geometry::make_collision_checker(map, replan::geometry::HiddenObstacles::included);
  LookupCounter lookups;
  // Forest samples often, so that the trees do not join around the gap first.
  const auto planner =
      make_mprrt(replan::planners::mprrt_noadv_description(), lookups, 3, {{"forest_probability", 0.5}});
  const Point start = *map.start;
  const Point goal = *map.goal;
  const WorldChanges no_changes;
  const PlanningContext unchanged{start, goal, known, no_changes, 0};
  // mprrt-noadv offers a path to the goal only once its trees are joined.
  REQUIRE(replan::testing::plan_until_path(*planner, unchanged, lookups, 100));
  REQUIRE(planner->may_advance());
  const std::vector<Point> path = planner->path().waypoints();
  REQUIRE(path.size() >= 9);

  // Two small squares land on the path, one on a long edge near each end; the part of the
  // tree between them is cut off both ways.
  const auto long_edge = [&path](std::size_t i) { return replan::geometry::distance(path[i], path[i + 1]) > 30; };
  std::size_t near_start = 1;
  while (near_start + 2 < path.size() && !long_edge(near_start)) ++near_start;
  std::size_t near_goal = path.size() - 2;
  while (near_goal > near_start && !long_edge(near_goal)) --near_goal;
  REQUIRE(near_start + 6 <= near_goal);
  const auto midpoint = [&path](std::size_t i) {
    return Point{(path[i].x + path[i + 1].x) / 2, (path[i].y + path[i + 1].y) / 2};
  };
  const auto first_id = static_cast<ObstacleId>(map.obstacles.size());
  const Box away = square({-100, -100}, 1);
  WorldChanges arrive;
  for (const auto& [id, edge] : {std::pair{first_id, near_start}, std::pair{first_id + 1, near_goal}}) {
    known.set_moving(id, square(midpoint(edge), 1));
    arrive.moved.push_back(MovedObstacle{id, away, square(midpoint(edge), 1)});
  }
  // No budget: the tick only prunes.
  planner->plan({start, goal, known, arrive, 0}, Budget::of_work(0, known, lookups));
  CHECK_FALSE(planner->may_advance());
  const Forest& forest = planner->forest();
  const Point cut_root = path[near_start + 1];
  std::optional<std::size_t> saved;
  for (std::size_t i = 0; i < forest.size(); ++i) {
    if (forest.tree(i).point(forest.tree(i).root()) == cut_root) saved = i;
  }
  REQUIRE(saved);
  const std::size_t saved_size = forest.tree(*saved).size();
  CHECK(saved_size >= near_goal - near_start);
  std::vector<Segment> saved_edges;
  forest.tree(*saved).append_edges(saved_edges);

  WorldChanges leave;
  for (const auto& moved : arrive.moved) {
    known.set_moving(moved.id, away);
    leave.moved.push_back({moved.id, moved.after, away});
  }
  // A budget of one unit: one iteration a call.
  bool reconnected = false;
  for (int step = 0; step < 200 && !reconnected; ++step) {
    const std::size_t nodes_before = planner->start_tree_size() + planner->goal_tree_size();
    const std::size_t forest_before = forest.size();
    planner->plan({start, goal, known, step == 0 ? leave : no_changes, 0}, Budget::of_work(1, known, lookups));
    bool still_saved = false;
    for (std::size_t i = 0; i < forest.size(); ++i) {
      still_saved = still_saved || forest.tree(i).point(forest.tree(i).root()) == cut_root;
    }
    if (still_saved) continue;
    reconnected = true;
    CHECK(forest.size() == forest_before - 1);
    const std::size_t nodes_after = planner->start_tree_size() + planner->goal_tree_size();
    // The saved nodes and at most one new node per tree; a merge keeps the joint once.
    CHECK(nodes_after + 1 >= nodes_before + saved_size);
    CHECK(nodes_after <= nodes_before + saved_size + 1);
    std::vector<Segment> search_edges;
    planner->append_search_tree_edges(search_edges);
    const std::set<Edge> in_search = undirected(search_edges);
    for (const Edge& edge : undirected(saved_edges)) CHECK(in_search.count(edge) == 1);
  }
  REQUIRE(reconnected);
  if (!planner->may_advance()) replan::testing::plan_until_path(*planner, unchanged, lookups, 100);
  REQUIRE(planner->may_advance());
  const Path& found = planner->path();
  CHECK(found.front() == start);
  CHECK(found.back() == goal);
  CHECK(found.is_free(known));
}

TEST_CASE("MP-RRT finds certified paths on both thesis maps", "[mprrt]") {
  for (const auto& description :
       {replan::planners::mprrt_adv_description(), replan::planners::mprrt_noadv_description()}) {
    for (const std::string map : {"data/maps/office.rmap", "data/maps/800.rmap"}) {
      const auto result = replan::testing::plan_on_static_map(description, map, 100);
      INFO(description.name << " on " << map);
      CHECK(result.uncertified == 0);
      CHECK(result.certified >= 97);
    }
  }
}

TEST_CASE("MP-RRT reaches the goal among the moving obstacles of map 1", "[mprrt]") {
  const replan::experiments::Scenario scenario = replan::testing::dynamic_office(60);
  for (const auto& description :
       {replan::planners::mprrt_adv_description(), replan::planners::mprrt_noadv_description()}) {
    int successes = 0;
    for (int run = 0; run < 10; ++run) {
      successes += replan::experiments::simulate_run(scenario, description, run).success;
    }
    INFO(description.name);
    CHECK(successes >= 8);
  }
}
