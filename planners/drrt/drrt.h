// DRRT, the Dynamic Rapidly-exploring Random Tree of Ferguson, Kalra & Stentz, "Replanning
// with RRTs" (ICRA 2006; the thesis's [FKS06], §2.4), in the thesis's variant (§4.2).
//
// As in the paper: the tree is rooted at the goal and the robot follows parent links back
// to it. When obstacles appear or move, InvalidateNodes marks the nodes whose edge to the
// parent they cut and TrimRRT removes those nodes with their descendants
// (drrt_invalidation.h); when that breaks the robot's path the tree is regrown, sampling
// with probability 0.4 in the vicinity of a trimmed point drawn from ERRT's waypoint cache.
//
// Where the thesis is followed rather than the paper:
// - Two trees (§4.2, point 1): while the goal tree does not reach the robot, a second tree
//   rooted at the robot grows with it; both are extended towards every sample with the
//   midpoint EXTEND (points 2 and 3), and once both reach the same sample the robot's tree
//   is merged into the goal tree, its root (the robot) then hanging from the joining
//   node. The paper grows the goal tree alone until it reaches the robot.
// - drrt-adv and drrt-noadv (point 4): while the trees are apart, -adv drives towards the
//   robot's tree's node nearest the goal, that tree re-rooted at the robot every tick it
//   moves; -noadv waits until they are joined.
//
// Decided here, as neither says:
// - The trees are trimmed at every change, not only when the robot's path is cut: the
//   paper's ReGrowRRT would remove the same nodes later, and a regrowth spanning several
//   ticks must not extend from nodes already cut.
// - The cache holds the points trimmed since the trees were last joined (the thesis's
//   "recently trimmed branches"): at a regrowth, those are the areas trimmed since the
//   last repair, as the paper's TrimRRT would remove them then.
// - "Vicinity" is the square of half-side `vicinity_radius` around the cached point.
// - A regrowth's first sample is the robot's position, as BidirectionalRrt first samples
//   the goal: an unobstructed goal tree node reconnects at once.
// - The robot's position becomes a node of the tree it follows each tick it has moved,
//   hanging from its next waypoint after one counted check: the path is then a branch,
//   and InvalidateNodes also covers the robot's own leg. Should that check fail, the
//   robot's tree starts afresh where the robot is.
// - The path is the tree's branch as it stands, never shortened (the paper follows parents).
#pragma once

#include <optional>
#include <vector>

#include "planners/core/planner.h"
#include "planners/core/planner_description.h"
#include "planners/core/rrt_tree.h"
#include "planners/core/waypoint_cache.h"
#include "planners/drrt/drrt_invalidation.h"

namespace replan::planners {

struct DrrtParameters {
  double waypoint_probability = 0.4;
  double vicinity_radius = 25;
  std::size_t trimmed_cache_size = 200;
};

// Does the robot drive while the trees are apart (thesis §4.2, point 4)?
enum class DrrtAdvance { while_disconnected, only_when_connected };

class Drrt final : public Planner {
 public:
  Drrt(PlannerSetup setup, const DrrtParameters& parameters, DrrtAdvance advance);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override;
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

 private:
  // A tree with its edges filed for invalidation.
  struct TrimmableTree {
    TrimmableTree(geometry::Point root, const PlannerSetup& setup, const geometry::Box& domain)
        : tree(root, setup.nearest_neighbors, setup.lookups), edges(domain) {}
    // As if newly built at `root`, keeping the storage (RrtTree::restart).
    void restart(geometry::Point root, const PlannerSetup& setup) {
      tree.restart(root, setup.nearest_neighbors, SubtreeExtents::not_kept);
      edges.clear();
    }
    RrtTree tree;
    BranchTrimmer edges;
  };

  TrimmableTree& followed() { return robot_tree_ ? *robot_tree_ : *goal_tree_; }
  void start_regrowth(const PlanningContext& context);
  void follow_robot(const PlanningContext& context);
  void trim_changed(const PlanningContext& context);
  void compact_if_sparse(TrimmableTree& trimmed);
  void grow(const PlanningContext& context, const Budget& budget);
  geometry::Point next_sample(const geometry::CollisionChecker& known);
  void merge(std::size_t robot_tree_node, std::size_t goal_tree_node);
  void publish_path();

  PlannerSetup setup_;
  DrrtAdvance advance_;
  double waypoint_probability_;
  double vicinity_radius_;
  std::size_t cache_size_;
  WaypointCache trimmed_points_;
  std::optional<TrimmableTree> goal_tree_;
  std::optional<TrimmableTree> robot_tree_;  // while the goal tree does not reach the robot
  // The last robot's tree after merging, kept so the next regrowth reuses its storage.
  std::optional<TrimmableTree> spare_robot_tree_;
  bool sampled_robot_ = false;  // the regrowth's first sample was drawn
  // The nodes of the followed tree that path_ was made of, robot first.
  std::vector<std::size_t> path_nodes_;
};

PlannerDescription drrt_adv_description();
PlannerDescription drrt_noadv_description();

}  // namespace replan::planners
