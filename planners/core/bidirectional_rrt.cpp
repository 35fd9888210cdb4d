#include "planners/core/bidirectional_rrt.h"

#include <algorithm>

#include "planners/core/extend.h"
#include "planners/core/sampling.h"

namespace replan::planners {

BidirectionalRrt::BidirectionalRrt(geometry::Point start, geometry::Point goal, geometry::NearestNeighborsKind kind,
                                   geometry::LookupCounter& lookups, geometry::ObstacleScope scope)
    : goal_(goal), scope_(scope), start_tree_(start, kind, lookups), goal_tree_(goal, kind, lookups) {
  start_tree_.reserve(reserved_nodes_per_tree);
  goal_tree_.reserve(reserved_nodes_per_tree);
}

bool BidirectionalRrt::iterate(Random& random, const geometry::CollisionChecker& known) {
  if (joint_) return true;
  geometry::Point sample = goal_;
  if (sampled_goal_) sample = sample_uniform(known, random);
  sampled_goal_ = true;
  const Extension from_start = extend(start_tree_, sample, known, scope_);
  const Extension from_goal = extend(goal_tree_, sample, known, scope_);
  if (from_start.result == ExtendResult::reached && from_goal.result == ExtendResult::reached) {
    joint_ = Joint{from_start.node, from_goal.node};
  }
  return joint_.has_value();
}

std::vector<geometry::Point> BidirectionalRrt::path() const {
  std::vector<geometry::Point> points = start_tree_.branch(joint_->start_node);
  std::reverse(points.begin(), points.end());
  const std::vector<geometry::Point> to_goal = goal_tree_.branch(joint_->goal_node);
  // Both branches hold the joining sample; keep it once.
  points.insert(points.end(), to_goal.begin() + 1, to_goal.end());
  return points;
}

std::vector<geometry::Point> BidirectionalRrt::path_towards_goal() const {
  std::vector<geometry::Point> points = start_tree_.branch(start_tree_.nearest(goal_));
  std::reverse(points.begin(), points.end());
  return points;
}

void BidirectionalRrt::append_edges(std::vector<geometry::Segment>& out) const {
  start_tree_.append_edges(out);
  goal_tree_.append_edges(out);
}

}  // namespace replan::planners
