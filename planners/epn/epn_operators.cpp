#include "planners/epn/epn_operators.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "planners/core/path.h"
#include "planners/core/sampling.h"

namespace replan::planners {
namespace {

// Uniform in {first, ..., last}.
std::size_t uniform_index(Random& random, std::size_t first, std::size_t last) {
  return first + static_cast<std::size_t>(random.below(last - first + 1));
}

// The nearest point strictly inside the open box the robot's centre may occupy.
geometry::Point inside_free_bounds(geometry::Point p, const geometry::CollisionChecker& known) {
  const geometry::Box& bounds = known.free_bounds();
  constexpr double up = std::numeric_limits<double>::infinity();
  return {std::clamp(p.x, std::nextafter(bounds.min.x, up), std::nextafter(bounds.max.x, -up)),
          std::clamp(p.y, std::nextafter(bounds.min.y, up), std::nextafter(bounds.max.y, -up))};
}

// One of the path's unfeasible segments, uniformly; none when it has none. Counted, then
// walked to: no list of them is made.
std::optional<std::size_t> pick_unfeasible_segment(const EpnPath& path, Random& random) {
  std::size_t unfeasible = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) unfeasible += path.node(i).crossings > 0 ? 1 : 0;
  if (unfeasible == 0) return std::nullopt;
  std::size_t skip = uniform_index(random, 0, unfeasible - 1);
  for (std::size_t i = 0;; ++i) {
    if (path.node(i).crossings == 0) continue;
    if (skip == 0) return i;
    --skip;
  }
}

// Twice the signed area of o, p, q: positive when q is to the left of o -> p.
double turn(geometry::Point o, geometry::Point p, geometry::Point q) {
  return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
}

// From a to b around the corners on one side of a -> b (`side` +1 left, -1 right): the
// convex hull's chain on that side, a and b included.
std::vector<geometry::Point> chain_around(geometry::Point a, geometry::Point b,
                                          const std::array<geometry::Point, 4>& corners, double side) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  std::vector<geometry::Point> candidates;  // the corners on that side, then b
  candidates.reserve(corners.size() + 1);
  for (const geometry::Point corner : corners) {
    if (turn(a, b, corner) * side >= 0) candidates.push_back(corner);
  }
  const auto along = [&](geometry::Point p) { return (p.x - a.x) * dx + (p.y - a.y) * dy; };
  std::sort(candidates.begin(), candidates.end(),
            [&](geometry::Point p, geometry::Point q) { return along(p) < along(q); });
  candidates.push_back(b);
  std::vector<geometry::Point> chain;
  chain.reserve(candidates.size() + 1);
  chain.push_back(a);
  for (const geometry::Point p : candidates) {
    // A chain around the left side turns right at every corner, and the other way round.
    while (chain.size() >= 2 && turn(chain[chain.size() - 2], chain.back(), p) * side >= 0) chain.pop_back();
    chain.push_back(p);
  }
  return chain;
}

}  // namespace

std::string_view to_string(EpnOperator op) {
  switch (op) {
    case EpnOperator::crossover:
      return "crossover";
    case EpnOperator::mutate_1:
      return "mutate_1";
    case EpnOperator::mutate_2:
      return "mutate_2";
    case EpnOperator::insert_delete:
      return "insert-delete";
    case EpnOperator::delete_node:
      return "delete";
    case EpnOperator::swap:
      return "swap";
    case EpnOperator::smooth:
      return "smooth";
    case EpnOperator::repair:
      return "repair";
  }
  return "?";
}

std::array<EpnPath, 2> crossover(const EpnPath& first, const EpnPath& second, Random& random) {
  // The first part keeps at least the robot's node, the second at least the goal.
  const std::size_t first_cut = uniform_index(random, 0, first.size() - 2);
  const std::size_t second_cut = uniform_index(random, 1, second.size() - 1);
  return {EpnPath::joined(first, first_cut, second, second_cut),
          EpnPath::joined(second, second_cut - 1, first, first_cut + 1)};
}

std::optional<EpnPath> mutate_1(const EpnPath& parent, const EpnOperatorTools& tools) {
  const std::size_t i = uniform_index(tools.random, 1, parent.size() - 2);
  const double radius = tools.settings.fine_tune_radius;
  const geometry::Point moved = inside_free_bounds({parent.point(i).x + tools.random.uniform(-radius, radius),
                                                    parent.point(i).y + tools.random.uniform(-radius, radius)},
                                                   tools.evaluator.known());
  if (!tools.evaluator.is_free(geometry::Segment{parent.point(i - 1), moved}) ||
      !tools.evaluator.is_free(geometry::Segment{moved, parent.point(i + 1)})) {
    return std::nullopt;
  }
  EpnPath child = parent;
  child.move_node(i, moved);
  child.mark_segment_free(i - 1);
  child.mark_segment_free(i);
  return child;
}

std::optional<EpnPath> mutate_2(const EpnPath& parent, const EpnOperatorTools& tools) {
  const std::size_t i = uniform_index(tools.random, 1, parent.size() - 2);
  EpnPath child = parent;
  child.move_node(
      i, sample_near(parent.point(i), tools.settings.large_move_radius, tools.evaluator.known(), tools.random));
  return child;
}

std::optional<EpnPath> insert_delete(const EpnPath& parent, const EpnOperatorTools& tools) {
  const std::optional<std::size_t> picked = pick_unfeasible_segment(parent, tools.random);
  if (!picked) return std::nullopt;
  const std::size_t segment = *picked;
  const geometry::Point from = parent.point(segment);
  const geometry::Point to = parent.point(segment + 1);
  const double t = tools.random.uniform01();
  const geometry::Point on_segment{from.x + t * (to.x - from.x), from.y + t * (to.y - from.y)};
  const double radius = std::max(distance(from, to) / 2, tools.settings.fine_tune_radius);
  EpnPath child = parent.copy_with_room(1);
  child.insert_node(segment + 1, sample_near(on_segment, radius, tools.evaluator.known(), tools.random));
  // Backwards, so that the indices still to visit stay put; the new node is not yet known.
  for (std::size_t i = child.size() - 2; i >= 1; --i) {
    const EpnPath::Node& node = child.node(i);
    if (i != segment + 1 && node.point_current && !node.point_free) child.erase_node(i);
  }
  return child;
}

std::optional<EpnPath> delete_node(const EpnPath& parent, const EpnOperatorTools& tools) {
  const std::size_t i = uniform_index(tools.random, 1, parent.size() - 2);
  EpnPath child = parent;
  if (!parent.feasible()) {
    child.erase_node(i);
    return child;
  }
  if (tools.evaluator.is_free(geometry::Segment{parent.point(i - 1), parent.point(i + 1)})) {
    child.erase_node(i);
    child.mark_segment_free(i - 1);
    return child;
  }
  if (!tools.random.chance(0.5)) return std::nullopt;
  child.erase_node(i);
  return child;
}

std::optional<EpnPath> swap_nodes(const EpnPath& parent, const EpnOperatorTools& tools) {
  const std::size_t i = uniform_index(tools.random, 1, parent.size() - 3);
  EpnPath child = parent;
  child.move_node(i, parent.point(i + 1));
  child.move_node(i + 1, parent.point(i));
  return child;
}

std::optional<EpnPath> smooth(const EpnPath& parent, const EpnOperatorTools& tools) {
  std::vector<double> turns(parent.size(), 0.0);
  double total = 0;
  for (std::size_t i = 1; i + 1 < parent.size(); ++i) {
    // The evaluation keeps the turns it measured.
    const EpnPath::Node& node = parent.node(i);
    turns[i] = node.turn_current ? node.turn : turn_angle(parent.point(i - 1), parent.point(i), parent.point(i + 1));
    total += turns[i];
  }
  if (!(total > 0)) return std::nullopt;
  // Sharper turns are more likely to be cut.
  double pick = tools.random.uniform(0, total);
  std::size_t i = 1;
  while (i + 2 < parent.size() && pick >= turns[i]) pick -= turns[i++];
  const geometry::Point corner = parent.point(i);
  const auto towards = [&](geometry::Point p) {
    const double fraction = 0.5 * (1 - tools.random.uniform01());  // in (0, 1/2]
    return geometry::Point{corner.x + fraction * (p.x - corner.x), corner.y + fraction * (p.y - corner.y)};
  };
  const geometry::Point before = towards(parent.point(i - 1));
  const geometry::Point after = towards(parent.point(i + 1));
  EpnPath child = parent.copy_with_room(1);
  child.move_node(i, before);
  child.insert_node(i + 1, after);
  return child;
}

std::optional<EpnPath> repair(const EpnPath& parent, const EpnOperatorTools& tools) {
  const std::optional<std::size_t> picked = pick_unfeasible_segment(parent, tools.random);
  if (!picked) return std::nullopt;
  const std::size_t segment = *picked;
  const geometry::Point a = parent.point(segment);
  const geometry::Point b = parent.point(segment + 1);
  if (a == b) return std::nullopt;  // a node inside an obstacle, with no direction to pull in
  const std::vector<ObstacleRegion> met = tools.evaluator.obstacle_regions(parent.segment(segment), 1);
  if (met.empty() || met.front().map_boundary) return std::nullopt;
  const geometry::Box& box = met.front().bounds;
  const double m = tools.settings.repair_margin;
  const std::array<geometry::Point, 4> corners{
      geometry::Point{box.min.x - m, box.min.y - m}, geometry::Point{box.max.x + m, box.min.y - m},
      geometry::Point{box.max.x + m, box.max.y + m}, geometry::Point{box.min.x - m, box.max.y + m}};
  const std::vector<geometry::Point> left = chain_around(a, b, corners, 1);
  const std::vector<geometry::Point> right = chain_around(a, b, corners, -1);
  const double left_length = polyline_length(left);
  const double right_length = polyline_length(right);
  bool take_left = left.size() > 2;
  if (left.size() > 2 && right.size() > 2) {
    take_left = tools.random.chance(right_length / (left_length + right_length));
  }
  const std::vector<geometry::Point>& detour = take_left ? left : right;
  if (detour.size() <= 2) return std::nullopt;
  EpnPath child = parent.copy_with_room(detour.size() - 2);
  for (std::size_t k = 1; k + 1 < detour.size(); ++k) {
    child.insert_node(segment + k, inside_free_bounds(detour[k], tools.evaluator.known()));
  }
  return child;
}

std::optional<EpnPath> apply_to_one(EpnOperator op, const EpnPath& parent, const EpnOperatorTools& tools) {
  switch (op) {
    case EpnOperator::mutate_1:
      return mutate_1(parent, tools);
    case EpnOperator::mutate_2:
      return mutate_2(parent, tools);
    case EpnOperator::insert_delete:
      return insert_delete(parent, tools);
    case EpnOperator::delete_node:
      return delete_node(parent, tools);
    case EpnOperator::swap:
      return swap_nodes(parent, tools);
    case EpnOperator::smooth:
      return smooth(parent, tools);
    case EpnOperator::repair:
      return repair(parent, tools);
    case EpnOperator::crossover:
      break;
  }
  return std::nullopt;
}

}  // namespace replan::planners
