#include "planners/ret/ret_kd_tree.h"

#include <algorithm>

namespace replan::planners {
namespace {

double coordinate(geometry::Point point, std::size_t axis) { return axis == 0 ? point.x : point.y; }

}  // namespace

BranchCounts BranchCountingKdTree::insert(geometry::Point point) {
  BranchCounts counts;
  const std::size_t added = nodes_.size();
  nodes_.push_back({point});
  if (root_ == none) {
    root_ = added;
  } else {
    std::size_t node = root_;
    for (std::size_t depth = 0;; ++depth) {
      const std::size_t axis = depth % 2;
      const bool lower = coordinate(point, axis) < coordinate(nodes_[node].point, axis);
      ++(lower ? counts.lower : counts.upper)[axis];
      std::size_t& child = lower ? nodes_[node].lower : nodes_[node].upper;
      if (child == none) {
        child = added;
        break;
      }
      node = child;
    }
  }
  if (nodes_.size() >= 2 * size_at_rebuild_) rebuild();
  return counts;
}

void BranchCountingKdTree::rebuild() {
  std::vector<geometry::Point> points;
  points.reserve(nodes_.size());
  for (const Node& node : nodes_) points.push_back(node.point);
  nodes_.clear();
  root_ = build(points, 0, points.size(), 0);
  size_at_rebuild_ = nodes_.size();
}

std::size_t BranchCountingKdTree::build(std::vector<geometry::Point>& points, std::size_t begin, std::size_t end,
                                        std::size_t depth) {
  if (begin == end) return none;
  const std::size_t axis = depth % 2;
  // A total order (the other axis breaks ties), so that the tree is the same with any
  // standard library.
  const auto first = points.begin() + static_cast<std::ptrdiff_t>(begin);
  const auto last = points.begin() + static_cast<std::ptrdiff_t>(end);
  std::sort(first, last, [axis](geometry::Point a, geometry::Point b) {
    const double a_key = coordinate(a, axis), b_key = coordinate(b, axis);
    if (a_key != b_key) return a_key < b_key;
    return coordinate(a, 1 - axis) < coordinate(b, 1 - axis);
  });
  const std::size_t median = begin + (end - begin) / 2;
  const std::size_t node = nodes_.size();
  nodes_.push_back({points[median]});
  const std::size_t lower = build(points, begin, median, depth + 1);
  const std::size_t upper = build(points, median + 1, end, depth + 1);
  nodes_[node].lower = lower;
  nodes_[node].upper = upper;
  return node;
}

}  // namespace replan::planners
