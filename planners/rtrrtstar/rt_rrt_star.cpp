#include "planners/rtrrtstar/rt_rrt_star.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "geometry/exact/box_ops.h"
#include "planners/core/parameter_table.h"
#include "planners/core/sampling.h"

namespace replan::planners {
namespace {

const ParameterTable<RtRrtStarParameters>& rt_rrt_star_parameter_table() {
  using Table = ParameterTable<RtRrtStarParameters>;
  static const Table table({
      Table::number(
          "steer_distance", 1, 1000, [](auto& s) -> auto& { return s.steer_distance; },
          "the longest edge, to which samples are steered and the near radius capped (the paper has neither): 40 "
          "units, four robot widths, a little over the thesis's RRT step so the density rule and not the step "
          "limits the tree"),
      Table::integer(
          "max_neighbours", 1, 1000, [](auto& s) -> auto& { return s.max_neighbours; },
          "the paper's k_max: a sample with this many nodes within the near radius is added only if its closest node "
          "is farther than min_separation; 10, which with min_separation bounds the density near 10 nodes per disc of "
          "radius 15, about 6600 nodes over map 1's free box at most"),
      Table::number(
          "min_separation", 0, 1000, [](auto& s) -> auto& { return s.min_separation; },
          "the paper's r_s, the least near radius and the distance beyond which a sample is added however dense the "
          "tree: 15 units, a robot width and a half"),
      Table::number(
          "goal_probability", 0, 1, [](auto& s) -> auto& { return s.goal_probability; },
          "the paper's alpha, the probability of a goal-directed sample: 0.1, the goal bias of the thesis's RRTs"),
      Table::number(
          "ellipse_divisor", 1, 1000, [](auto& s) -> auto& { return s.ellipse_divisor; },
          "the paper's beta: once a path exists, a share 1/beta of the other samples is uniform and the rest fall in "
          "the ellipse that can hold a shorter path; 2, half and half, to keep exploring for moving obstacles' "
          "sake while improving the path"),
  });
  return table;
}

bool is_finite(double cost) { return cost < RootedCostTree::unreachable; }

}  // namespace

RtRrtStar::RtRrtStar(PlannerSetup setup, const RtRrtStarParameters& parameters)
    : setup_(std::move(setup)), parameters_(parameters) {}

void RtRrtStar::plan(const PlanningContext& context, const Budget& budget) {
  if (!tree_) {
    tree_.emplace(context.robot, setup_.nearest_neighbors, setup_.lookups);
    const geometry::Box& free = context.known.free_bounds();
    area_ = free.width() * free.height();
    path_ = Path({context.robot});
    path_nodes_ = {tree_->root()};
    ++restarts_;
  }
  follow_robot(context, budget);
  pending_.add(context.changes, context.known.robot_half_size());
  repair(context, budget);
  while (!budget.exhausted()) expand_and_rewire(context, budget);
  publish_path(context);
}

void RtRrtStar::follow_robot(const PlanningContext& context, const Budget& budget) {
  // The run loop dropped the waypoints the robot passed, and moved the first one to the
  // robot when it stopped between two.
  path_nodes_.erase(path_nodes_.begin(), path_nodes_.end() - static_cast<std::ptrdiff_t>(path_.size()));
  if (path_nodes_.front() != RootedCostTree::no_node && tree_->point(path_nodes_.front()) != context.robot) {
    path_nodes_.front() = RootedCostTree::no_node;
  }
  // The root is the node the robot stands on or heads for: once it has left the root,
  // the next node of its path is the root.
  std::size_t root = tree_->root();
  if (path_nodes_.front() != RootedCostTree::no_node) {
    root = path_nodes_.front();
  } else if (path_nodes_.size() > 1) {
    root = path_nodes_[1];
  }
  if (root != tree_->root()) change_root(root);
  const auto leg_free = [&](std::size_t node) {
    return tree_->point(node) == context.robot ||
           (!budget.exhausted() && context.known.is_free(geometry::Segment{context.robot, tree_->point(node)}));
  };
  leg_blocked_ = !leg_free(tree_->root());
  if (!leg_blocked_ || budget.exhausted()) return;
  const std::size_t nearest = *tree_->index().nearest(context.robot);
  if (nearest != tree_->root() && leg_free(nearest)) {
    change_root(nearest);
    leg_blocked_ = false;
  }
}

void RtRrtStar::change_root(std::size_t node) {
  tree_->reroot(node);
  root_queue_.clear();
}

void RtRrtStar::repair(const PlanningContext& context, const Budget& budget) {
  while (!budget.exhausted()) {
    if (candidates_.empty()) {
      region_.reset();
      if (pending_.empty()) return;
      region_ = pending_.take();
      gather_candidates(*region_);
      continue;
    }
    check_candidate(candidates_.back(), context.known);
    candidates_.pop_back();
  }
}

void RtRrtStar::gather_candidates(const ChangedRegion& region) {
  tree_->index().within_radius(region.centre(), region.reach(parameters_.steer_distance), near_);
  const geometry::Box extent = region.extent();
  for (const std::size_t node : near_) {
    // An edge meeting the region has both ends in the look-up, so the edges to the
    // parents of the nodes found are all there are.
    if (tree_->parent(node) == RootedCostTree::no_node) continue;
    if (geometry::overlaps(extent, geometry::bounding_box({tree_->point(tree_->parent(node)), tree_->point(node)}))) {
      candidates_.push_back(node);
    }
  }
}

void RtRrtStar::check_candidate(std::size_t node, const geometry::CollisionChecker& known) {
  // Since it was gathered, the node may have been hung elsewhere or become the root.
  const std::size_t parent = tree_->parent(node);
  if (parent == RootedCostTree::no_node) return;
  const geometry::Segment segment{tree_->point(parent), tree_->point(node)};
  const geometry::Box extent = geometry::bounding_box(segment);
  const bool blocked = tree_->edge_blocked(node);
  const bool may_change = blocked ? region_->vacated && geometry::overlaps(*region_->vacated, extent)
                                  : geometry::overlaps(region_->occupied, extent);
  if (!may_change) return;
  const bool free = known.is_free(segment);
  if (free == blocked) tree_->set_edge_blocked(node, !free);
}

double RtRrtStar::near_radius() const {
  const double n = static_cast<double>(tree_->size());
  const double radius = std::sqrt(area_ * static_cast<double>(parameters_.max_neighbours) / (std::numbers::pi * n));
  return std::min(parameters_.steer_distance, std::max(parameters_.min_separation, radius));
}

bool RtRrtStar::has_goal_path() const {
  return goal_node_ != RootedCostTree::no_node && is_finite(tree_->cost(goal_node_));
}

geometry::Point RtRrtStar::draw_sample(const PlanningContext& context) {
  const double draw = setup_.random.uniform01();
  const double alpha = parameters_.goal_probability;
  if (draw > 1 - alpha) return context.goal;
  if (draw <= (1 - alpha) / parameters_.ellipse_divisor || !has_goal_path()) {
    return sample_uniform(context.known, setup_.random);
  }
  return sample_in_ellipse(context, tree_->cost(goal_node_));
}

geometry::Point RtRrtStar::sample_in_ellipse(const PlanningContext& context, double cost) {
  const geometry::Point root = tree_->point(tree_->root());
  const geometry::Point goal = context.goal;
  const double focal = geometry::distance(root, goal);
  const double half_major = cost / 2;
  const double half_minor = std::sqrt(std::max(cost * cost - focal * focal, 0.0)) / 2;
  const double along_x = focal > 0 ? (goal.x - root.x) / focal : 1;
  const double along_y = focal > 0 ? (goal.y - root.y) / focal : 0;
  const geometry::Point centre{(root.x + goal.x) / 2, (root.y + goal.y) / 2};
  const geometry::Box& free = context.known.free_bounds();
  // Rejection twice: into the unit disc, then into the free box; the ellipse holds the
  // root and the goal, both inside the box, so both end.
  while (true) {
    const double u = setup_.random.uniform(-1, 1);
    const double v = setup_.random.uniform(-1, 1);
    if (u * u + v * v > 1) continue;
    const geometry::Point p{centre.x + half_major * u * along_x - half_minor * v * along_y,
                            centre.y + half_major * u * along_y + half_minor * v * along_x};
    if (free.min.x < p.x && p.x < free.max.x && free.min.y < p.y && p.y < free.max.y) return p;
  }
}

void RtRrtStar::expand_and_rewire(const PlanningContext& context, const Budget& budget) {
  geometry::Point sample = draw_sample(context);
  const std::size_t closest = *tree_->index().nearest(sample);
  const geometry::Point from = tree_->point(closest);
  const double gap = geometry::distance(from, sample);
  if (gap > parameters_.steer_distance) {
    const double scale = parameters_.steer_distance / gap;
    sample = {from.x + scale * (sample.x - from.x), from.y + scale * (sample.y - from.y)};
  }
  if (gap == 0) {
    random_queue_.push_front(closest);
  } else if (!budget.exhausted() && context.known.is_free(geometry::Segment{from, sample})) {
    add_node(sample, closest, context, budget);
  }
  rewire_random_nodes(context, budget);
  rewire_from_root(context, budget);
}

void RtRrtStar::add_node(geometry::Point sample, std::size_t closest, const PlanningContext& context,
                         const Budget& budget) {
  if (budget.exhausted()) return;
  tree_->index().within_radius(sample, near_radius(), near_);
  const double gap = geometry::distance(tree_->point(closest), sample);
  const bool new_goal = sample == context.goal && goal_node_ == RootedCostTree::no_node;
  if (!new_goal && near_.size() >= parameters_.max_neighbours && gap <= parameters_.min_separation) {
    random_queue_.push_front(closest);
    return;
  }
  // The closest node's edge is checked; a near node is tried only if it reaches the
  // sample cheaper, cheapest first, and the first free one is the best.
  std::size_t parent = closest;
  const double through_closest = tree_->cost(closest) + gap;
  std::vector<std::pair<double, std::size_t>> cheaper;
  for (const std::size_t node : near_) {
    const double through = tree_->cost(node) + geometry::distance(tree_->point(node), sample);
    if (through < through_closest) cheaper.emplace_back(through, node);
  }
  std::sort(cheaper.begin(), cheaper.end());
  for (const auto& [through, node] : cheaper) {
    if (budget.exhausted()) break;
    if (context.known.is_free(geometry::Segment{tree_->point(node), sample})) {
      parent = node;
      break;
    }
  }
  const std::size_t added = tree_->add(sample, parent);
  if (new_goal) goal_node_ = added;
  random_queue_.push_front(added);
}

template <typename Rewired>
void RtRrtStar::rewire_near(std::size_t node, const PlanningContext& context, const Budget& budget, Rewired rewired) {
  // A node's ancestors and itself never gain through it: their costs are no higher.
  for (const std::size_t neighbour : near_) {
    const double through = tree_->cost(node) + geometry::distance(tree_->point(node), tree_->point(neighbour));
    if (!(through < tree_->cost(neighbour))) continue;
    if (budget.exhausted()) return;
    if (context.known.is_free(geometry::Segment{tree_->point(node), tree_->point(neighbour)})) {
      tree_->set_parent(neighbour, node);
      rewired(neighbour);
    }
  }
}

void RtRrtStar::rewire_random_nodes(const PlanningContext& context, const Budget& budget) {
  while (!random_queue_.empty() && !budget.exhausted()) {
    const std::size_t node = random_queue_.front();
    random_queue_.pop_front();
    tree_->index().within_radius(tree_->point(node), near_radius(), near_);
    rewire_near(node, context, budget, [&](std::size_t rewired) { random_queue_.push_back(rewired); });
  }
}

void RtRrtStar::rewire_from_root(const PlanningContext& context, const Budget& budget) {
  swept_.resize(tree_->size(), 0);
  if (root_queue_.empty()) {
    ++sweeps_;
    root_queue_.push_back(tree_->root());
    swept_[tree_->root()] = sweeps_;
  }
  if (budget.exhausted()) return;
  const std::size_t node = root_queue_.front();
  root_queue_.pop_front();
  tree_->index().within_radius(tree_->point(node), near_radius(), near_);
  rewire_near(node, context, budget, [](std::size_t) {});
  for (const std::size_t neighbour : near_) {
    if (swept_[neighbour] == sweeps_) continue;
    swept_[neighbour] = sweeps_;
    root_queue_.push_back(neighbour);
  }
}

void RtRrtStar::publish_path(const PlanningContext& context) {
  path_nodes_.clear();
  std::vector<geometry::Point> waypoints;
  if (tree_->point(tree_->root()) != context.robot || leg_blocked_) {
    waypoints.push_back(context.robot);
    path_nodes_.push_back(RootedCostTree::no_node);
  }
  if (!leg_blocked_) {
    std::size_t target = goal_node_;
    if (!has_goal_path()) {
      // The node that promises the shortest way to the goal.
      double best = RootedCostTree::unreachable;
      for (std::size_t node = 0; node < tree_->size(); ++node) {
        const double promise = tree_->cost(node) + geometry::distance(tree_->point(node), context.goal);
        if (promise < best) {
          best = promise;
          target = node;
        }
      }
    }
    for (const std::size_t node : tree_->branch_to(target)) {
      waypoints.push_back(tree_->point(node));
      path_nodes_.push_back(node);
    }
  }
  path_ = Path(std::move(waypoints));
}

void RtRrtStar::append_tree_edges(std::vector<geometry::Segment>& out) const {
  if (tree_) tree_->append_edges(out);
}

PlannerDescription rt_rrt_star_description() {
  return {"rt-rrt-star",
          "RT-RRT* (Naderi et al. 2015): one tree rooted at the robot, grown and rewired around it within each tick's "
          "budget; the nodes behind obstacles cost infinity until the rewiring hangs them elsewhere",
          rt_rrt_star_parameter_table().declarations(), planner_factory<RtRrtStar>(rt_rrt_star_parameter_table()),
          "K. Naderi, J. Rajamäki and P. Hämäläinen, RT-RRT*: a real-time path planning algorithm based on RRT*, "
          "Proceedings of the 8th ACM SIGGRAPH Conference on Motion in Games, 2015"};
}

}  // namespace replan::planners
