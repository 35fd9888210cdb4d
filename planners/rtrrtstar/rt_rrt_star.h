// RT-RRT* of Naderi, Rajamäki & Hämäläinen, "RT-RRT*: a real-time path planning algorithm
// based on RRT*" (Motion in Games, 2015).
//
// As in the paper: one tree rooted at the agent is kept for the whole run and grown and
// rewired within each tick's budget (Expand-and-Rewire): a sample is added when fewer than
// k_max nodes lie within the near radius or its closest node is farther than r_s, hanging
// from the near node that reaches it cheapest, and queued for rewiring (RewireRandomNodes);
// the rewiring from the root sweeps the whole tree outwards from the root, restarted when
// the root changes (RewireFromRoot). Samples are drawn towards the goal with probability
// alpha; the others are uniform, but once a path to the goal exists a share 1 - 1/beta of
// them falls in the ellipse of points whose distances to root and goal add up to less
// than the path's cost. The agent moves towards the root, and when it reaches it the next
// node of the path becomes the root. Dynamic obstacles make the cost-to-reach of the nodes
// behind them infinite, so the rewiring hangs those nodes elsewhere. With no path to the
// goal, the agent heads for the node minimising cost-to-reach plus distance to the goal.
//
// Departures from the paper:
// - The budget is of work, polled before every counted question (C.C. and N.N.), so a tick
//   never spends more than a budget of whole units at the default weights of one; the
//   paper's is a time slice.
// - A goal-directed sample is the goal itself, steered; the paper samples on the line from
//   the tree's node closest to the goal to the goal.
// - Samples are steered to at most delta from their closest node (the paper adds them
//   where drawn), and the near radius, sqrt(mu k_max / (pi n)) bounded below by r_s as in
//   the paper, is capped at delta; so no edge is longer than delta and a repair's look-up
//   around an obstacle finds every edge it cuts. The goal is always added when reached.
// - Which edges obstacles block is learnt as RRTX does (core/pending_changes.h): the tree
//   edges near a changed obstacle are re-checked, blocked ones where it was, free ones
//   where it is; the paper re-checks the edges on a node's way to the root.
// - RewireFromRoot rewires one node per expansion, and RewireRandomNodes drains its queue.
// - The robot's leg to the root is checked every tick; when blocked, the node nearest the
//   robot becomes the root if its leg is free, else the robot waits.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "planners/core/pending_changes.h"
#include "planners/core/planner.h"
#include "planners/core/planner_description.h"
#include "planners/rtrrtstar/rooted_cost_tree.h"

namespace replan::planners {

struct RtRrtStarParameters {
  double steer_distance = 40;
  std::size_t max_neighbours = 10;
  double min_separation = 15;
  double goal_probability = 0.1;
  double ellipse_divisor = 2;
};

class RtRrtStar final : public Planner {
 public:
  RtRrtStar(PlannerSetup setup, const RtRrtStarParameters& parameters);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

  const std::optional<RootedCostTree>& tree() const { return tree_; }

 private:
  void follow_robot(const PlanningContext& context, const Budget& budget);
  void repair(const PlanningContext& context, const Budget& budget);
  void gather_candidates(const ChangedRegion& region);
  void check_candidate(std::size_t node, const geometry::CollisionChecker& known);
  void expand_and_rewire(const PlanningContext& context, const Budget& budget);
  geometry::Point draw_sample(const PlanningContext& context);
  geometry::Point sample_in_ellipse(const PlanningContext& context, double cost);
  void add_node(geometry::Point sample, std::size_t closest, const PlanningContext& context, const Budget& budget);
  void rewire_random_nodes(const PlanningContext& context, const Budget& budget);
  void rewire_from_root(const PlanningContext& context, const Budget& budget);
  // Hangs each near node from `node` where that is cheaper and free; the rewired ones are
  // passed to `rewired`. Stops when the budget does.
  template <typename Rewired>
  void rewire_near(std::size_t node, const PlanningContext& context, const Budget& budget, Rewired rewired);
  double near_radius() const;
  bool has_goal_path() const;
  void publish_path(const PlanningContext& context);
  void change_root(std::size_t node);

  PlannerSetup setup_;
  RtRrtStarParameters parameters_;
  double area_ = 0;
  std::optional<RootedCostTree> tree_;
  std::size_t goal_node_ = RootedCostTree::no_node;
  std::deque<std::size_t> random_queue_;  // Q_r
  std::deque<std::size_t> root_queue_;    // Q_s
  std::vector<std::uint64_t> swept_;      // per node: the root sweep that queued it
  std::uint64_t sweeps_ = 0;
  PendingChanges pending_;
  std::optional<ChangedRegion> region_;
  std::vector<std::size_t> candidates_;  // nodes whose edge to the parent is left to check
  bool leg_blocked_ = false;             // the robot's leg to the root, this tick
  std::vector<std::size_t> path_nodes_;  // per waypoint of path_: its node, or no_node
  std::vector<std::size_t> near_;
};

PlannerDescription rt_rrt_star_description();

}  // namespace replan::planners
