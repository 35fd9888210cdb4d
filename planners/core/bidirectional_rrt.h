// The RRT-Connect variant every RRT planner of the thesis uses (§4.2): two trees, rooted
// at the robot and at the goal; each iteration extends both towards one random sample
// (with the midpoint rule of extend.h), and the trees are joined when both reach it.
#pragma once

#include <optional>
#include <vector>

#include "geometry/base/random.h"
#include "geometry/collision/collision_checker.h"
#include "planners/core/rrt_tree.h"

namespace replan::planners {

class BidirectionalRrt {
 public:
  BidirectionalRrt(geometry::Point start, geometry::Point goal, geometry::NearestNeighborsKind kind,
                   geometry::LookupCounter& lookups,
                   geometry::ObstacleScope scope = geometry::ObstacleScope::static_and_moving);

  // One iteration; true once the trees are joined. The first iteration samples the goal
  // itself, so a straight free path is found at once.
  bool iterate(Random& random, const geometry::CollisionChecker& known);
  bool connected() const { return joint_.has_value(); }
  // Start to goal through the joining sample; only once connected.
  std::vector<geometry::Point> path() const;
  // Start to the start tree's node nearest the goal: where a planner that advances while
  // the trees are apart sends the robot (one look-up).
  std::vector<geometry::Point> path_towards_goal() const;

  const RrtTree& start_tree() const { return start_tree_; }
  const RrtTree& goal_tree() const { return goal_tree_; }
  void append_edges(std::vector<geometry::Segment>& out) const;

 private:
  // Room for most searches' trees from the start (a few hundred nodes each on the thesis's
  // maps), so that growing them copies nothing; bigger trees still double. Much more (4096)
  // measured slower: arrays that large come from the system as fresh pages every search.
  static constexpr std::size_t reserved_nodes_per_tree = 1024;

  struct Joint {
    std::size_t start_node;
    std::size_t goal_node;
  };

  geometry::Point goal_;
  geometry::ObstacleScope scope_;
  RrtTree start_tree_;
  RrtTree goal_tree_;
  bool sampled_goal_ = false;
  std::optional<Joint> joint_;
};

}  // namespace replan::planners
