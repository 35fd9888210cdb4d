// RRTX of Otte & Frazzoli, "RRTX: Asymptotically optimal single-query sampling-based motion
// planning with quick replanning" (IJRR 35(7), 2016).
//
// As in the paper: a graph grown from the goal by random samples saturated towards their
// nearest node, each joined to every node within the shrinking ball radius
// r = min(gamma (log n / n)^(1/2), delta); the shortest-path tree to the goal kept in it
// through g, lmc and the priority queue (rrtx_graph.h); when obstacles appear, move or
// vanish, the edges they cut are blocked, the nodes hanging from them orphaned with their
// descendants and the rewiring cascade re-settles the costs, and edges they leave come free
// and lower the costs through them; the robot follows parent pointers to the goal.
//
// Departures from the paper:
// - Edges are undirected and the consistency margin epsilon is 0 (rrtx_graph.h), and the
//   queue is drained rather than stopped once the robot's node is consistent: with either
//   of the paper's shortcuts a node's cost would not be its shortest-path cost.
// - Running neighbours are never culled: the graph keeps the edges each node made, so
//   the cascade runs over the same graph however the radius shrinks.
// - An edge blocked when made is kept at infinite cost (the paper keeps free ones only),
//   so it comes free when a moving obstacle leaves it.
// - A sample is saturated to the ball radius r rather than to delta (which caps r): a
//   sample beyond r of its nearest node would have no neighbour to hang from.
// - n in the radius counts the node being added, so the first sample has a radius.
// - gamma is the paper's lower bound 2 (1 + 1/d)^(1/d) (mu / zeta_d)^(1/d) for d = 2, with
//   mu the area of the whole free box, which exceeds the free space's measure.
// - While the robot has no path, its position is sampled with probability robot_bias (the
//   paper waits for uniform samples to reach it), and a sample at a node is dropped.
// - The graph stops growing at max_nodes while the robot has a path: every moving obstacle
//   re-checks the edges near it every tick, and past that size the repairs would outgrow
//   the tick's budget.
// - The repairs spend the budget like growth: a changed region's look-up and edge checks
//   stop when the budget runs out and go on the next tick (core/pending_changes.h). The
//   cascade asks the known world nothing, so it always runs to the end, past a wall-clock
//   budget too: the tree the robot follows is settled for all the planner has learnt.
// - The robot's leg to the node it heads for is checked every tick (one C.C.); when it is
//   blocked or that node has lost its path, the robot joins the node within delta with
//   the least leg plus cost whose leg is free (the paper's updateRobot, in one look-up).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "planners/core/pending_changes.h"
#include "planners/core/planner.h"
#include "planners/core/planner_description.h"
#include "planners/rrtx/rrtx_graph.h"

namespace replan::planners {

struct RrtxParameters {
  double steer_distance = 30;
  double robot_bias = 0.1;
  std::size_t max_nodes = 1500;
};

class Rrtx final : public Planner {
 public:
  Rrtx(PlannerSetup setup, const RrtxParameters& parameters);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

  // The graph as it stands (empty before the first plan()), for tests and pictures.
  const std::optional<RrtxGraph>& graph() const { return graph_; }
  // The ball radius for the next node.
  double ball_radius() const;

 private:
  void start(const PlanningContext& context);
  void repair(const PlanningContext& context, const Budget& budget);
  void gather_candidates(const ChangedRegion& region);
  void check_candidate(std::size_t edge, const geometry::CollisionChecker& known);
  void grow_once(const PlanningContext& context);
  void connect_robot(const PlanningContext& context);
  void publish_path(geometry::Point robot);

  PlannerSetup setup_;
  RrtxParameters parameters_;
  double gamma_ = 0;
  std::optional<RrtxGraph> graph_;
  std::unique_ptr<geometry::NearestNeighbors> index_;
  PendingChanges pending_;
  std::optional<ChangedRegion> region_;   // the region being repaired
  std::vector<std::size_t> candidates_;   // its edges left to check
  std::vector<std::uint64_t> edge_seen_;  // per edge: the gathering that last met it
  std::uint64_t gatherings_ = 0;
  std::size_t target_ = RrtxGraph::no_node;  // the node the robot heads for
  std::vector<std::size_t> path_nodes_;      // the nodes of path_, its last ones
  std::vector<std::size_t> near_;            // look-up results, kept for their capacity
};

PlannerDescription rrtx_description();

}  // namespace replan::planners
