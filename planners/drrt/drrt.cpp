#include "planners/drrt/drrt.h"

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "planners/core/extend.h"
#include "planners/core/parameter_table.h"
#include "planners/core/sampling.h"

namespace replan::planners {
namespace {

// `node` and its ancestors, `node` first.
std::vector<std::size_t> chain_to_root(const RrtTree& tree, std::size_t node) {
  std::vector<std::size_t> chain;
  for (; node != RrtTree::no_parent; node = tree.parent(node)) chain.push_back(node);
  return chain;
}

std::vector<geometry::Point> points_of(const RrtTree& tree, const std::vector<std::size_t>& nodes) {
  std::vector<geometry::Point> points;
  points.reserve(nodes.size());
  for (const std::size_t node : nodes) points.push_back(tree.point(node));
  return points;
}

const ParameterTable<DrrtParameters>& drrt_parameter_table() {
  using Table = ParameterTable<DrrtParameters>;
  static const Table table({
      Table::number(
          "waypoint_probability", 0, 1, [](auto& s) -> auto& { return s.waypoint_probability; },
          "probability of sampling in the vicinity of a recently trimmed point rather than uniformly: 0.4, as "
          "tuned by Ferguson et al. 2006 and kept by the thesis (§4.2)"),
      Table::number(
          "vicinity_radius", 1, 800, [](auto& s) -> auto& { return s.vicinity_radius; },
          "half-side of the square around a trimmed point where such samples fall, which neither source gives: 25 "
          "units, two and a half robot widths, room to step round an obstacle the robot's size (10 to 100 measured "
          "alike on the thesis's dynamic maps)"),
      Table::integer(
          "trimmed_cache_size", 1, 1000000, [](auto& s) -> auto& { return s.trimmed_cache_size; },
          "capacity of ERRT's waypoint cache holding the trimmed points, replaced at random when full, which neither "
          "source gives: 200, about what is trimmed from one joining of the trees to the next on the thesis's dynamic "
          "maps (medians 111 and 254 points; 50 to unbounded measured alike)"),
  });
  return table;
}

}  // namespace

Drrt::Drrt(PlannerSetup setup, const DrrtParameters& parameters, DrrtAdvance advance)
    : setup_(std::move(setup)),
      advance_(advance),
      waypoint_probability_(parameters.waypoint_probability),
      vicinity_radius_(parameters.vicinity_radius),
      cache_size_(parameters.trimmed_cache_size),
      trimmed_points_(cache_size_) {}

void Drrt::plan(const PlanningContext& context, const Budget& budget) {
  if (!goal_tree_) {
    goal_tree_.emplace(context.goal, setup_, context.known.map_bounds());
    start_regrowth(context);
    ++restarts_;
  }
  follow_robot(context);
  trim_changed(context);
  // The robot's node went with a trimmed branch: its path to the goal is cut.
  if (!robot_tree_ && !goal_tree_->tree.contains(path_nodes_.front())) start_regrowth(context);
  if (robot_tree_) grow(context, budget);
  goal_tree_->edges.file_new_edges(goal_tree_->tree);
  if (robot_tree_) robot_tree_->edges.file_new_edges(robot_tree_->tree);
  publish_path();
  compact_if_sparse(*goal_tree_);
  if (robot_tree_) compact_if_sparse(*robot_tree_);
}

bool Drrt::may_advance() const {
  return path_.size() > 1 && (advance_ == DrrtAdvance::while_disconnected || !robot_tree_);
}

void Drrt::append_tree_edges(std::vector<geometry::Segment>& out) const {
  if (goal_tree_) goal_tree_->tree.append_edges(out);
  if (robot_tree_) robot_tree_->tree.append_edges(out);
}

// A regrowth starts often (every few ticks among moving obstacles): a recycled tree spares
// the allocations and page faults of growing a new one's storage again.
void Drrt::start_regrowth(const PlanningContext& context) {
  if (!robot_tree_) robot_tree_.swap(spare_robot_tree_);
  if (robot_tree_) {
    robot_tree_->restart(context.robot, setup_);
  } else {
    robot_tree_.emplace(context.robot, setup_, context.known.map_bounds());
  }
  sampled_robot_ = false;
  path_nodes_ = {robot_tree_->tree.root()};
}

void Drrt::trim_changed(const PlanningContext& context) {
  if (context.changes.empty()) return;
  const std::vector<geometry::Box> boxes = changed_obstacle_boxes(context.changes, context.known.robot_half_size());
  for (TrimmableTree* trimmed : {&*goal_tree_, robot_tree_ ? &*robot_tree_ : nullptr}) {
    if (!trimmed) continue;
    trimmed_points_.add_plan(trimmed->edges.trim(trimmed->tree, boxes, context.known), setup_.random);
  }
}

// Trimmed nodes keep their storage, and a goal tree that loses most of its nodes to the
// moving obstacles would otherwise hold every node it ever had (tens of thousands for a
// thousand live on the thesis's dynamic maps), each new one touching fresh memory.
// Compacted once the removed outnumber the live, each node is moved a bounded number of
// times on average. Compaction keeps the nodes' order and the index's keys, so the
// trimming decides its candidates in the same order and the look-ups answer the same.
void Drrt::compact_if_sparse(TrimmableTree& trimmed) {
  RrtTree& tree = trimmed.tree;
  if (tree.removed_count() <= tree.size()) return;
  const std::vector<std::size_t> renumbered = tree.compact();
  trimmed.edges.renumber(tree, renumbered);
  if (&trimmed == &followed()) {
    for (std::size_t& node : path_nodes_) node = renumbered[node];
  }
}

void Drrt::follow_robot(const PlanningContext& context) {
  if (path_.empty()) return;
  TrimmableTree& trimmed = followed();
  RrtTree& tree = trimmed.tree;
  // The run loop dropped the waypoints the robot passed; the last node it passed leads.
  path_nodes_.erase(path_nodes_.begin(), path_nodes_.end() - static_cast<std::ptrdiff_t>(path_.size()));
  if (tree.point(path_nodes_.front()) != context.robot) {
    // The robot's leg lies on a checked edge only up to rounding, so it is checked itself.
    const std::size_t next = path_nodes_[1];
    if (!context.known.is_free(geometry::Segment{tree.point(next), context.robot})) {
      start_regrowth(context);
      return;
    }
    path_nodes_.front() = tree.add(context.robot, next);
  }
  if (!robot_tree_ || tree.root() == path_nodes_.front()) return;
  // -adv drove along the robot's tree: its root follows the robot, and each edge on the
  // way to the old root now belongs to its other end.
  const std::vector<std::size_t> reversed = chain_to_root(tree, path_nodes_.front());
  tree.reroot(path_nodes_.front());
  for (const std::size_t node : reversed) {
    if (tree.parent(node) != RrtTree::no_parent) trimmed.edges.refile_edge(tree, node);
  }
}

void Drrt::grow(const PlanningContext& context, const Budget& budget) {
  while (!budget.exhausted()) {
    const geometry::Point sample = next_sample(context.known);
    const Extension from_robot = extend(robot_tree_->tree, sample, context.known);
    const Extension from_goal = extend(goal_tree_->tree, sample, context.known);
    if (from_robot.result == ExtendResult::reached && from_goal.result == ExtendResult::reached) {
      merge(from_robot.node, from_goal.node);
      return;
    }
  }
}

geometry::Point Drrt::next_sample(const geometry::CollisionChecker& known) {
  if (!sampled_robot_) {
    sampled_robot_ = true;
    return robot_tree_->tree.point(robot_tree_->tree.root());
  }
  if (trimmed_points_.size() > 0 && setup_.random.chance(waypoint_probability_)) {
    return sample_near(*trimmed_points_.sample(setup_.random), vicinity_radius_, known, setup_.random);
  }
  return sample_uniform(known, setup_.random);
}

void Drrt::merge(std::size_t robot_tree_node, std::size_t goal_tree_node) {
  RrtTree& from = robot_tree_->tree;
  RrtTree& into = goal_tree_->tree;
  const std::size_t robot = from.root();
  // Hung from the joining node, the robot's tree keeps its edges with their directions
  // reversed on the way from the joint to the robot.
  from.reroot(robot_tree_node);
  const std::vector<GraftedNode> grafted = into.graft(goal_tree_node, from, robot_tree_node);
  path_nodes_ = {std::find_if(grafted.begin(), grafted.end(), [robot](const GraftedNode& node) {
                   return node.source == robot;
                 })->target};
  spare_robot_tree_.swap(robot_tree_);
  trimmed_points_ = WaypointCache(cache_size_);
}

void Drrt::publish_path() {
  if (robot_tree_ && advance_ == DrrtAdvance::while_disconnected) {
    const RrtTree& tree = robot_tree_->tree;
    path_nodes_ = chain_to_root(tree, tree.nearest(goal_tree_->tree.point(goal_tree_->tree.root())));
    std::reverse(path_nodes_.begin(), path_nodes_.end());
  } else if (robot_tree_) {
    path_nodes_ = {robot_tree_->tree.root()};
  } else {
    path_nodes_ = chain_to_root(goal_tree_->tree, path_nodes_.front());
  }
  path_ = Path(points_of(followed().tree, path_nodes_));
}

namespace {

// The two variants differ only in when the robot drives.
PlannerDescription drrt_description(std::string name, std::string_view drives, DrrtAdvance advance) {
  return {std::move(name),
          "DRRT (Ferguson et al. 2006): trims a goal-rooted tree where changes cut it and regrows it near the cuts; " +
              std::string(drives),
          drrt_parameter_table().declarations(), planner_factory<Drrt>(drrt_parameter_table(), advance)};
}

}  // namespace

PlannerDescription drrt_adv_description() {
  return drrt_description("drrt-adv", "drives towards the goal while the trees are apart",
                          DrrtAdvance::while_disconnected);
}

PlannerDescription drrt_noadv_description() {
  return drrt_description("drrt-noadv", "drives only while the trees are joined", DrrtAdvance::only_when_connected);
}

}  // namespace replan::planners
