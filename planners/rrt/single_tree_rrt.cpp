#include "planners/rrt/single_tree_rrt.h"

#include <algorithm>

#include "planners/core/path.h"

namespace replan::planners {

SingleTreeRrt::SingleTreeRrt(geometry::Point start, geometry::Point goal, double step, BlockedExtension blocked,
                             geometry::NearestNeighborsKind kind, geometry::LookupCounter& lookups,
                             geometry::ObstacleScope scope)
    : goal_(goal), step_(step), blocked_(blocked), scope_(scope), tree_(start, kind, lookups) {
  if (start == goal) goal_node_ = tree_.root();
}

SingleTreeRrt::Extension SingleTreeRrt::extend(geometry::Point target, const geometry::CollisionChecker& known) {
  const Extension extension = step_towards(target, known);
  if (extension.contact) settle_blocked(extension, known);
  return extension;
}

SingleTreeRrt::Extension SingleTreeRrt::step_towards(geometry::Point target, const geometry::CollisionChecker& known) {
  Extension extension;
  extension.near = tree_.nearest(target);
  const geometry::Point from = tree_.point(extension.near);
  const double length = distance(from, target);
  if (length == 0) return extension;
  if (length > step_) {
    const double fraction = step_ / length;
    target = {from.x + fraction * (target.x - from.x), from.y + fraction * (target.y - from.y)};
  }
  extension.contact = known.first_contact({from, target}, scope_);
  if (!extension.contact) extension.added = add(target, extension.near, known);
  return extension;
}

void SingleTreeRrt::settle_blocked(const Extension& blocked, const geometry::CollisionChecker& known) {
  if (blocked_ == BlockedExtension::trapped) return;
  const geometry::Point from = tree_.point(blocked.near);
  const geometry::Point contact = blocked.contact->point;
  const geometry::Point midpoint{from.x + (contact.x - from.x) / 2, from.y + (contact.y - from.y) / 2};
  // The contact point is a rounded construction: the motion to the midpoint is certified
  // by a check of its own.
  if (midpoint == from || !known.is_free(geometry::Segment{from, midpoint}, scope_)) return;
  add(midpoint, blocked.near, known);
}

std::size_t SingleTreeRrt::add(geometry::Point point, std::size_t parent, const geometry::CollisionChecker& known) {
  const std::size_t node = tree_.add(point, parent);
  if (goal_node_) return node;
  if (point == goal_) {
    goal_node_ = node;
  } else if (distance(point, goal_) <= step_ && known.is_free(geometry::Segment{point, goal_}, scope_)) {
    goal_node_ = tree_.add(goal_, node);
  }
  return node;
}

std::vector<geometry::Point> SingleTreeRrt::path() const {
  std::vector<geometry::Point> points = tree_.branch(*goal_node_);
  std::reverse(points.begin(), points.end());
  return points;
}

}  // namespace replan::planners
