#include "planners/rrtx/rrtx.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "geometry/exact/box_ops.h"
#include "planners/core/parameter_table.h"
#include "planners/core/sampling.h"

namespace replan::planners {
namespace {

const ParameterTable<RrtxParameters>& rrtx_parameter_table() {
  using Table = ParameterTable<RrtxParameters>;
  static const Table table({
      Table::number(
          "steer_distance", 1, 1000, [](auto& s) -> auto& { return s.steer_distance; },
          "the paper's delta, the cap of the ball radius and so the longest edge: 30 units, three robot widths, the "
          "thesis's RRT step, short enough that a repair's look-up around a moving obstacle meets few edges"),
      Table::number(
          "robot_bias", 0, 1, [](auto& s) -> auto& { return s.robot_bias; },
          "probability of sampling the robot's position while it has no path, which the paper does not do: 0.1, the "
          "goal bias of the thesis's RRTs, so the goal-rooted graph reaches the robot as an RRT reaches its goal"),
      Table::integer(
          "max_nodes", 2, 1000000, [](auto& s) -> auto& { return s.max_nodes; },
          "size past which the graph grows only while the robot has no path, which the paper does not have: 1500 "
          "nodes, about 1 per 300 square units of the thesis's maps, with which every one of 10 runs reached the "
          "goal on dynamic-map1, dynamic-map2, partially-known-map1 and unknown-map1"),
  });
  return table;
}

bool is_finite(double cost) { return cost < RrtxGraph::unreachable; }

}  // namespace

Rrtx::Rrtx(PlannerSetup setup, const RrtxParameters& parameters)
    : setup_(std::move(setup)),
      parameters_(parameters),
      index_(geometry::make_nearest_neighbors(setup_.nearest_neighbors, setup_.lookups)) {}

double Rrtx::ball_radius() const {
  const double n = static_cast<double>(graph_ ? graph_->size() + 1 : 2);
  return std::min(gamma_ * std::sqrt(std::log(n) / n), parameters_.steer_distance);
}

void Rrtx::start(const PlanningContext& context) {
  const geometry::Box& free = context.known.free_bounds();
  const double area = free.width() * free.height();
  gamma_ = 2 * std::sqrt(1.5 * area / std::numbers::pi);
  graph_.emplace(context.goal);
  index_->insert(graph_->goal(), context.goal);
  ++restarts_;
}

void Rrtx::plan(const PlanningContext& context, const Budget& budget) {
  if (!graph_) start(context);
  pending_.add(context.changes, context.known.robot_half_size());
  repair(context, budget);
  connect_robot(context);
  // Past max_nodes the graph grows only while the robot has no path.
  while (!budget.exhausted() && (graph_->size() < parameters_.max_nodes || target_ == RrtxGraph::no_node)) {
    grow_once(context);
  }
  publish_path(context.robot);
}

void Rrtx::repair(const PlanningContext& context, const Budget& budget) {
  while (!budget.exhausted()) {
    if (candidates_.empty()) {
      region_.reset();
      if (pending_.empty()) break;
      region_ = pending_.take();
      gather_candidates(*region_);
      continue;
    }
    const std::size_t edge = candidates_.back();
    candidates_.pop_back();
    check_candidate(edge, context.known);
  }
  graph_->propagate_orphans();
  graph_->reduce_inconsistency();
}

void Rrtx::gather_candidates(const ChangedRegion& region) {
  index_->within_radius(region.centre(), region.reach(parameters_.steer_distance), near_);
  edge_seen_.resize(graph_->edges().size(), 0);
  ++gatherings_;
  const geometry::Box extent = region.extent();
  for (const std::size_t node : near_) {
    for (const std::size_t edge : graph_->edges_of(node)) {
      if (edge_seen_[edge] == gatherings_) continue;
      edge_seen_[edge] = gatherings_;
      const RrtxGraph::Edge& e = graph_->edge(edge);
      if (geometry::overlaps(extent, geometry::bounding_box({graph_->point(e.a), graph_->point(e.b)}))) {
        candidates_.push_back(edge);
      }
    }
  }
}

void Rrtx::check_candidate(std::size_t edge, const geometry::CollisionChecker& known) {
  const RrtxGraph::Edge& e = graph_->edge(edge);
  const geometry::Segment segment{graph_->point(e.a), graph_->point(e.b)};
  const geometry::Box extent = geometry::bounding_box(segment);
  // A blocked edge can only come free where the obstacle was; a free one can only be
  // blocked where it is now.
  const bool may_change = e.blocked ? region_->vacated && geometry::overlaps(*region_->vacated, extent)
                                    : geometry::overlaps(region_->occupied, extent);
  if (!may_change) return;
  const bool free = known.is_free(segment);
  if (e.blocked && free) {
    graph_->unblock(edge);
  } else if (!e.blocked && !free) {
    graph_->block(edge);
  }
}

void Rrtx::grow_once(const PlanningContext& context) {
  const double radius = ball_radius();
  geometry::Point sample = target_ == RrtxGraph::no_node && setup_.random.chance(parameters_.robot_bias)
                               ? context.robot
                               : sample_uniform(context.known, setup_.random);
  const std::size_t nearest = *index_->nearest(sample);
  const geometry::Point from = graph_->point(nearest);
  const double gap = geometry::distance(from, sample);
  if (gap == 0) return;
  if (gap > radius) {
    const double scale = radius / gap;
    sample = {from.x + scale * (sample.x - from.x), from.y + scale * (sample.y - from.y)};
  }
  if (!context.known.is_free(sample)) return;
  index_->within_radius(sample, radius, near_);
  // Saturation puts the nearest node at the radius, up to rounding.
  if (!std::binary_search(near_.begin(), near_.end(), nearest)) near_.insert(near_.begin(), nearest);
  // findParent over the neighbours, each edge checked once and kept either way.
  std::vector<std::pair<std::size_t, bool>> neighbours;
  std::size_t parent = RrtxGraph::no_node;
  double lmc = RrtxGraph::unreachable;
  for (const std::size_t neighbour : near_) {
    const bool free = context.known.is_free(geometry::Segment{sample, graph_->point(neighbour)});
    neighbours.emplace_back(neighbour, free);
    const double through = geometry::distance(sample, graph_->point(neighbour)) + graph_->lookahead(neighbour);
    if (free && through < lmc) {
      parent = neighbour;
      lmc = through;
    }
  }
  if (parent == RrtxGraph::no_node) return;
  const std::size_t node = graph_->add_node(sample);
  index_->insert(node, sample);
  for (const auto& [neighbour, free] : neighbours) graph_->add_edge(node, neighbour, !free);
  graph_->set_parent(node, parent, lmc);
  graph_->verify_queue(node);
  graph_->reduce_inconsistency();
}

void Rrtx::connect_robot(const PlanningContext& context) {
  const geometry::Point robot = context.robot;
  // The run loop dropped the waypoints the robot passed: the first node left leads.
  const std::size_t remaining = path_.empty() ? 0 : path_.size() - 1;
  target_ = remaining > 0 ? path_nodes_[path_nodes_.size() - remaining] : RrtxGraph::no_node;
  if (robot == context.goal) {
    target_ = graph_->goal();
    return;
  }
  const auto leg_free = [&](std::size_t node) {
    return graph_->point(node) == robot || context.known.is_free(geometry::Segment{robot, graph_->point(node)});
  };
  if (target_ != RrtxGraph::no_node && is_finite(graph_->cost_to_goal(target_)) && leg_free(target_)) return;
  target_ = RrtxGraph::no_node;
  index_->within_radius(robot, parameters_.steer_distance, near_);
  std::vector<std::pair<double, std::size_t>> joins;
  for (const std::size_t node : near_) {
    const double cost = graph_->cost_to_goal(node);
    if (is_finite(cost)) joins.emplace_back(geometry::distance(robot, graph_->point(node)) + cost, node);
  }
  std::sort(joins.begin(), joins.end());
  for (const auto& [cost, node] : joins) {
    if (leg_free(node)) {
      target_ = node;
      return;
    }
  }
}

void Rrtx::publish_path(geometry::Point robot) {
  path_nodes_.clear();
  std::vector<geometry::Point> waypoints{robot};
  if (target_ != RrtxGraph::no_node && is_finite(graph_->cost_to_goal(target_))) {
    // Parent pointers lead to the goal in fewer steps than there are nodes.
    for (std::size_t node = target_; node != RrtxGraph::no_node && path_nodes_.size() <= graph_->size();
         node = graph_->parent(node)) {
      path_nodes_.push_back(node);
    }
    if (path_nodes_.back() == graph_->goal()) {
      for (const std::size_t node : path_nodes_) waypoints.push_back(graph_->point(node));
      if (waypoints[1] == robot) waypoints.erase(waypoints.begin());
    } else {
      path_nodes_.clear();
    }
  }
  path_ = Path(std::move(waypoints));
}

void Rrtx::append_tree_edges(std::vector<geometry::Segment>& out) const {
  if (!graph_) return;
  for (std::size_t node = 0; node < graph_->size(); ++node) {
    if (graph_->parent(node) != RrtxGraph::no_node)
      out.push_back({graph_->point(node), graph_->point(graph_->parent(node))});
  }
}

PlannerDescription rrtx_description() {
  return {"rrtx",
          "RRTX (Otte & Frazzoli 2016): a goal-rooted shortest-path graph whose rewiring cascades re-settle every cost "
          "when obstacles appear, move or vanish; the robot follows parent pointers",
          rrtx_parameter_table().declarations(), planner_factory<Rrtx>(rrtx_parameter_table()),
          "M. Otte and E. Frazzoli, RRTX: Asymptotically optimal single-query sampling-based motion planning with "
          "quick replanning, International Journal of Robotics Research 35(7), 2016"};
}

}  // namespace replan::planners
