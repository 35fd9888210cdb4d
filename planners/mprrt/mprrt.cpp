#include "planners/mprrt/mprrt.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "geometry/exact/box_ops.h"
#include "planners/core/extend.h"
#include "planners/core/parameter_table.h"
#include "planners/core/sampling.h"
#include "planners/mprrt/changed_regions.h"

namespace replan::planners {
namespace {

// The nodes whose edge from their parent is blocked now, parents before children (in
// the order of RrtTree::subtree). `new_edge_child`, a child of the root, has its edge
// checked whatever the changes. If the tree keeps its subtree extents, the walk enters
// only the subtrees whose box meets a region, the others holding no edge to check.
std::vector<std::size_t> blocked_edges(const RrtTree& tree, const ChangedRegions& regions,
                                       const geometry::CollisionChecker& known,
                                       std::size_t new_edge_child = RrtTree::no_parent) {
  std::vector<std::size_t> blocked;
  if (regions.empty()) {
    if (new_edge_child != RrtTree::no_parent &&
        !known.is_free(geometry::Segment{tree.point(tree.parent(new_edge_child)), tree.point(new_edge_child)})) {
      blocked.push_back(new_edge_child);
    }
    return blocked;
  }
  // Breadth first, the list itself the queue, as subtree() walks.
  const bool pruned = tree.subtree_extents() == SubtreeExtents::kept;
  std::vector<std::size_t> entered{tree.root()};
  for (std::size_t next = 0; next < entered.size(); ++next) {
    const std::size_t node = entered[next];
    if (node != tree.root()) {
      const geometry::Segment edge{tree.point(tree.parent(node)), tree.point(node)};
      if ((node == new_edge_child || regions.meet(geometry::bounding_box(edge))) && !known.is_free(edge)) {
        blocked.push_back(node);
      }
    }
    for (const std::size_t child : tree.children(node)) {
      if (!pruned || child == new_edge_child || regions.meet(tree.subtree_extent(child))) entered.push_back(child);
    }
  }
  return blocked;
}

// Cuts the subtrees of `heads` (parents before children) off `tree`, the deepest first,
// so that `keep` sees each piece as it stands once the pieces below it are gone.
template <typename Keep>
void cut_off(RrtTree& tree, const std::vector<std::size_t>& heads, Keep keep) {
  for (auto head = heads.rbegin(); head != heads.rend(); ++head) {
    keep(*head);
    tree.remove_subtree(*head);
  }
}

// The id that grafting gave `source_node`, which must be among the nodes grafted.
std::size_t grafted_id(const std::vector<GraftedNode>& grafted, std::size_t source_node) {
  return std::find_if(grafted.begin(), grafted.end(),
                      [source_node](const GraftedNode& node) { return node.source == source_node; })
      ->target;
}

}  // namespace

MpRrt::MpRrt(PlannerSetup setup, const MpRrtParameters& parameters, AdvanceWhile advance)
    : setup_(std::move(setup)),
      advance_(advance),
      forest_probability_(parameters.forest_probability),
      forest_(parameters.forest_size, parameters.min_saved_tree_size, setup_.lookups) {}

void MpRrt::plan(const PlanningContext& context, const Budget& budget) {
  if (!start_tree_) {
    start_tree_.emplace(context.robot, setup_.nearest_neighbors, setup_.lookups, SubtreeExtents::kept);
    goal_tree_.emplace(context.goal, setup_.nearest_neighbors, setup_.lookups, SubtreeExtents::kept);
    ++restarts_;
  } else {
    compact_search_trees();
    prune(context, prepend(context.robot));
  }
  bool connected = goal_node_.has_value();
  while (!connected && !budget.exhausted()) connected = iterate(context);
  if (connected) {
    publish_branch(*goal_node_);
  } else if (advance_ == AdvanceWhile::disconnected) {
    publish_branch(start_tree_->nearest(context.goal));
  } else {
    publish_branch(start_tree_->root());
  }
}

bool MpRrt::may_advance() const {
  return path_.size() > 1 && (advance_ == AdvanceWhile::disconnected || goal_node_.has_value());
}

void MpRrt::compact_search_trees() {
  // Once removed nodes outnumber live ones, so that each compaction costs at most two
  // steps per node removed since the last. No id of the goal tree is kept across ticks.
  if (goal_tree_ && goal_tree_->removed_count() > goal_tree_->size()) goal_tree_->compact();
  if (start_tree_->removed_count() <= start_tree_->size()) return;
  const std::vector<std::size_t> renumbered = start_tree_->compact();
  for (std::size_t& node : path_nodes_) node = renumbered[node];
  if (goal_node_) goal_node_ = renumbered[*goal_node_];
}

std::size_t MpRrt::prepend(geometry::Point robot) {
  // The run loop moves the robot only along path_, dropping the waypoints it passes, so
  // path_'s waypoints are the last of path_nodes_ and the robot is on the edge into the
  // first of them that is still ahead.
  if (path_.empty() || path_.front() != robot || path_.size() > path_nodes_.size()) {
    throw std::logic_error("MpRrt::plan: the robot left the path it was given");
  }
  const std::size_t passed = path_nodes_.size() - path_.size();
  if (start_tree_->point(path_nodes_[passed]) == robot) {
    start_tree_->reroot(path_nodes_[passed]);
    return RrtTree::no_parent;
  }
  const std::size_t ahead = path_nodes_[passed + 1];
  start_tree_->reroot(start_tree_->add(robot, ahead));
  return ahead;
}

void MpRrt::prune(const PlanningContext& context, std::size_t new_edge_child) {
  const ChangedRegions regions(context.changes, context.known.robot_half_size());
  // The forest first, so that the pieces added below are not checked twice.
  for (RrtTree& tree : forest_.take_all()) {
    cut_off(tree, blocked_edges(tree, regions, context.known), [&](std::size_t head) { forest_.save(tree, head); });
    forest_.add(std::move(tree));
  }
  if (goal_tree_) {
    cut_off(*goal_tree_, blocked_edges(*goal_tree_, regions, context.known),
            [&](std::size_t head) { forest_.save(*goal_tree_, head); });
  }
  const std::vector<std::size_t> heads = blocked_edges(*start_tree_, regions, context.known, new_edge_child);
  // The piece holding the goal is the one under the blocked edge nearest the goal.
  std::size_t goal_head = RrtTree::no_parent;
  if (goal_node_) {
    for (std::size_t node = *goal_node_; node != RrtTree::no_parent && goal_head == RrtTree::no_parent;
         node = start_tree_->parent(node)) {
      if (std::find(heads.begin(), heads.end(), node) != heads.end()) goal_head = node;
    }
  }
  cut_off(*start_tree_, heads, [&](std::size_t head) {
    if (head != goal_head) {
      forest_.save(*start_tree_, head);
      return;
    }
    RrtTree piece = new_goal_tree(start_tree_->point(head));
    const std::vector<GraftedNode> grafted = piece.graft(piece.root(), *start_tree_, head);
    piece.reroot(grafted_id(grafted, *goal_node_));
    goal_tree_ = std::move(piece);
    goal_node_.reset();
    sample_goal_next_ = true;
  });
}

bool MpRrt::iterate(const PlanningContext& context) {
  // SelectSample: the goal, a forest tree's root, or a uniform sample.
  geometry::Point sample = context.goal;
  std::optional<std::size_t> forest_tree;
  if (sample_goal_next_) {
    sample_goal_next_ = false;
  } else if (!forest_.empty() && setup_.random.chance(forest_probability_)) {
    forest_tree = setup_.random.below(forest_.size());
    sample = forest_.tree(*forest_tree).point(forest_.tree(*forest_tree).root());
  } else {
    sample = sample_uniform(context.known, setup_.random);
  }
  const Extension from_start = extend(*start_tree_, sample, context.known);
  const Extension from_goal = extend(*goal_tree_, sample, context.known);
  const bool start_reached = from_start.result == ExtendResult::reached;
  const bool goal_reached = from_goal.result == ExtendResult::reached;
  if (forest_tree && (start_reached || goal_reached)) {
    RrtTree saved = forest_.take(*forest_tree);
    if (start_reached) {
      start_tree_->graft(from_start.node, saved, saved.root());
    } else {
      goal_tree_->graft(from_goal.node, saved, saved.root());
    }
    forest_.recycle(std::move(saved));
  }
  if (start_reached && goal_reached) merge(from_start.node, from_goal.node);
  return goal_node_.has_value();
}

void MpRrt::merge(std::size_t start_node, std::size_t goal_tree_node) {
  const std::size_t goal = goal_tree_->root();
  goal_tree_->reroot(goal_tree_node);
  goal_node_ = grafted_id(start_tree_->graft(start_node, *goal_tree_, goal_tree_node), goal);
  merged_goal_tree_ = std::move(goal_tree_);
  goal_tree_.reset();
}

RrtTree MpRrt::new_goal_tree(geometry::Point root) {
  if (!merged_goal_tree_) return forest_.new_tree(root, setup_.nearest_neighbors, SubtreeExtents::kept);
  RrtTree tree = std::move(*merged_goal_tree_);
  merged_goal_tree_.reset();
  tree.restart(root, setup_.nearest_neighbors, SubtreeExtents::kept);
  return tree;
}

void MpRrt::publish_branch(std::size_t node) {
  path_nodes_.clear();
  for (; node != RrtTree::no_parent; node = start_tree_->parent(node)) path_nodes_.push_back(node);
  std::reverse(path_nodes_.begin(), path_nodes_.end());
  std::vector<geometry::Point> waypoints;
  waypoints.reserve(path_nodes_.size());
  for (const std::size_t on_path : path_nodes_) waypoints.push_back(start_tree_->point(on_path));
  path_ = Path(std::move(waypoints));
}

std::size_t MpRrt::start_tree_size() const { return start_tree_ ? start_tree_->size() : 0; }

std::size_t MpRrt::goal_tree_size() const { return goal_tree_ ? goal_tree_->size() : 0; }

void MpRrt::append_search_tree_edges(std::vector<geometry::Segment>& out) const {
  if (start_tree_) start_tree_->append_edges(out);
  if (goal_tree_) goal_tree_->append_edges(out);
}

void MpRrt::append_tree_edges(std::vector<geometry::Segment>& out) const {
  append_search_tree_edges(out);
  forest_.append_edges(out);
}

namespace {

const ParameterTable<MpRrtParameters>& mprrt_parameter_table() {
  using Table = ParameterTable<MpRrtParameters>;
  static const Table table({
      Table::number(
          "forest_probability", 0, 1, [](auto& s) -> auto& { return s.forest_probability; },
          "chance that a sample is the root of a forest tree rather than a uniform one: 0.1, Zucker et al.'s value, "
          "which the thesis kept (section 4.2)"),
      Table::integer(
          "forest_size", 0, 10000, [](auto& s) -> auto& { return s.forest_size; },
          "most trees the forest holds, the oldest replaced when it is full: 25 in the thesis (section 4.2); 0 keeps "
          "none"),
      Table::integer(
          "min_saved_tree_size", 1, 100000, [](auto& s) -> auto& { return s.min_saved_tree_size; },
          "fewest nodes of a cut-off subtree worth saving in the forest: 5 in the thesis (section 4.2), since smaller "
          "pieces are cheaper to regrow than to keep checking"),
  });
  return table;
}

PlannerDescription mprrt_description(std::string name, std::string summary, AdvanceWhile advance) {
  return {std::move(name), std::move(summary), mprrt_parameter_table().declarations(),
          planner_factory<MpRrt>(mprrt_parameter_table(), advance)};
}

}  // namespace

PlannerDescription mprrt_adv_description() {
  return mprrt_description("mprrt-adv",
                           "MP-RRT (Zucker et al. 2007): keeps a forest of cut-off subtrees and reconnects them; "
                           "drives towards the node nearest the goal while its trees are apart",
                           AdvanceWhile::disconnected);
}

PlannerDescription mprrt_noadv_description() {
  return mprrt_description("mprrt-noadv",
                           "MP-RRT (Zucker et al. 2007): keeps a forest of cut-off subtrees and reconnects them; "
                           "waits until its trees are joined",
                           AdvanceWhile::connected);
}

}  // namespace replan::planners
