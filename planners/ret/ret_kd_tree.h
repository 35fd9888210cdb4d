// The kd-tree whose insertions RET's fitness reads (Martin, Wright & Sheppard 2007; thesis
// §2.6 and §2.7): a 2-d tree over one search tree's nodes, splitting on x and y in turn.
// The paper rebalances after a threshold of insertions; here the tree is rebuilt with median
// splits whenever its size has doubled since the last rebuild, so it stays within a factor
// of balanced at an amortised O(log^2 n) a node. Each insertion reports the branches it
// took. It serves the fitness only: nearest-neighbour look-ups go through the search
// tree's own counted index.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "geometry/exact/primitives.h"

namespace replan::planners {

// The branches an insertion took, per split axis (0 for x, 1 for y): towards smaller
// coordinates (`lower`) or towards equal and greater ones (`upper`).
struct BranchCounts {
  std::array<int, 2> lower{};
  std::array<int, 2> upper{};
};

class BranchCountingKdTree {
 public:
  // Adds `point` as a leaf; the counts are of the tree as it stood before the insertion.
  BranchCounts insert(geometry::Point point);
  std::size_t size() const { return nodes_.size(); }

 private:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);

  struct Node {
    geometry::Point point;
    std::size_t lower = none;
    std::size_t upper = none;
  };

  void rebuild();
  // Builds the subtree of `points[begin, end)` at `depth`; returns its root.
  std::size_t build(std::vector<geometry::Point>& points, std::size_t begin, std::size_t end, std::size_t depth);

  std::vector<Node> nodes_;
  std::size_t root_ = none;
  std::size_t size_at_rebuild_ = 0;
};

}  // namespace replan::planners
