// MP-RRT, the multipartite RRT of Zucker, Kuffner & Branicky, "Multipartite RRTs for
// rapid replanning in dynamic environments", ICRA 2007 (the thesis's [ZKB07]; thesis
// §2.5, algorithms MPRRTSearch, PruneAndPrepend and SelectSample), as the thesis built
// it (§4.2).
//
// Each tick, PruneAndPrepend: the robot's position becomes the root of the start tree;
// every edge now blocked is cut, in the search trees and in the forest alike; the pieces
// that hold neither the robot nor the goal go to the forest (forest.h). Then, while the
// trees are apart, SelectSample draws a forest tree's root or a uniform sample, both trees
// are extended towards it, a forest tree that a tree reaches is grafted onto it, and the
// trees merge when both reach the sample.
//
// Where the thesis is followed rather than the paper:
// - two trees, rooted at the robot and at the goal, each sample extended into both with
//   the midpoint EXTEND, merged when both reach it (§4.2, points 1-3); the paper grows one
//   goal-biased tree. The paper's Connect towards a forest root is the same single EXTEND:
//   with the midpoint rule, repeating it would only creep towards the contact.
// - the forest keeps at most 25 trees, replacing the oldest, and no tree under 5 nodes;
//   a subtree is tried with probability 0.1 (§4.2).
// - mprrt-adv drives towards the start tree's node nearest the goal while the trees are
//   apart, as the paper does; mprrt-noadv waits until they are joined (§4.2, point 4).
// - the path is not smoothed: the thesis lists no smoothing among its RRT details, and
//   unsmoothed the robot stays on tree edges, so its new root lies on the edge it drives.
//
// Decided here, as neither says:
// - the robot's position is linked to the node it drives towards and made the root; if
//   that motion is blocked, the rest of the tree is cut off (the paper's failed ReRoot,
//   after which the old tree joins the forest).
// - when the merged tree is cut, the piece holding the goal becomes the goal tree again,
//   re-rooted at the goal; the pieces of a cut forest tree stay in the forest on the same
//   terms as any other (5 nodes, 25 trees).
// - only edges whose bounding box meets an obstacle that moved or appeared this tick are
//   checked again, each check counted: the others were free at the last tick and nothing
//   new reaches them.
// - the goal is the sample of the first iteration after the trees come apart, as in
//   bidirectional_rrt.h, so a straight way to it is found at once; with a goal tree the
//   paper's goal bias has no other use.
// - the forest tree whose root is the sample is drawn uniformly; one that both trees
//   reach joins the start tree, and the trees merge there.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "planners/core/planner.h"
#include "planners/core/planner_description.h"
#include "planners/core/rrt_tree.h"
#include "planners/mprrt/forest.h"

namespace replan::planners {

// The thesis's -adv / -noadv (§4.2, point 4).
enum class AdvanceWhile {
  disconnected,  // towards the start tree's node nearest the goal until the trees join
  connected,     // only along a path to the goal
};

struct MpRrtParameters {
  double forest_probability = 0.1;
  std::size_t forest_size = 25;
  std::size_t min_saved_tree_size = 5;
};

class MpRrt final : public Planner {
 public:
  MpRrt(PlannerSetup setup, const MpRrtParameters& parameters, AdvanceWhile advance);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override;
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

  const Forest& forest() const { return forest_; }
  // Nodes in the tree rooted at the robot and in the goal tree (0 once merged).
  std::size_t start_tree_size() const;
  std::size_t goal_tree_size() const;
  // The edges of both search trees, for checking what the forest's trees became.
  void append_search_tree_edges(std::vector<geometry::Segment>& out) const;

 private:
  // Makes the robot's position the root; returns the child whose edge from it is new
  // (RrtTree::no_parent when the robot stands on a node).
  std::size_t prepend(geometry::Point robot);
  // Renumbers a search tree's nodes densely when most of its ids are of removed nodes:
  // each tick's cuts, grafts and merges remove and re-add much of the trees.
  void compact_search_trees();
  void prune(const PlanningContext& context, std::size_t new_edge_child);
  // One iteration of the search; true once the goal is in the start tree.
  bool iterate(const PlanningContext& context);
  void merge(std::size_t start_node, std::size_t goal_tree_node);
  // A tree with just `root` for the goal piece of a cut, in the last merged goal tree's
  // storage: that is about the piece's size, where a forest spare is most often far smaller.
  RrtTree new_goal_tree(geometry::Point root);
  void publish_branch(std::size_t node);

  PlannerSetup setup_;
  AdvanceWhile advance_;
  double forest_probability_;
  std::optional<RrtTree> start_tree_;     // rooted at the robot
  std::optional<RrtTree> goal_tree_;      // rooted at the goal while the trees are apart
  std::optional<std::size_t> goal_node_;  // the goal's node in the start tree once merged
  Forest forest_;
  // The goal tree's storage once merged, kept for the next goal piece.
  std::optional<RrtTree> merged_goal_tree_;
  bool sample_goal_next_ = true;
  std::vector<std::size_t> path_nodes_;  // the start tree's nodes under path_'s waypoints
};

PlannerDescription mprrt_adv_description();
PlannerDescription mprrt_noadv_description();

}  // namespace replan::planners
