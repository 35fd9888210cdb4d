// LaValle's RRT (thesis §2.1, algorithms BuildRRT and Extend): one tree rooted at the
// start, grown towards targets the planner chooses, each extension at most one step long,
// until a node within a step of the goal reaches it by a free motion.
#pragma once

#include <optional>
#include <vector>

#include "geometry/collision/collision_checker.h"
#include "planners/core/rrt_tree.h"

namespace replan::planners {

// What an extension whose motion meets an obstacle adds.
enum class BlockedExtension {
  trapped,   // nothing: LaValle's Extend (thesis §2.1)
  midpoint,  // the midpoint between the nearest node and the contact: the thesis's (§4.2, point 2)
};

class SingleTreeRrt {
 public:
  // What one extension did.
  struct Extension {
    std::size_t near = 0;                      // the node it started from
    std::optional<std::size_t> added;          // the node it added, if any
    std::optional<geometry::Contact> contact;  // where its motion met an obstacle, if it did
  };

  SingleTreeRrt(geometry::Point start, geometry::Point goal, double step, BlockedExtension blocked,
                geometry::NearestNeighborsKind kind, geometry::LookupCounter& lookups,
                geometry::ObstacleScope scope = geometry::ObstacleScope::static_and_moving);

  // Moves at most a step from the node nearest `target` towards it (one look-up, one
  // check); adds the end if the motion is free, else applies the tree's BlockedExtension
  // (the midpoint costs one more check). A node added within a step of the goal is tried
  // against it (one more check).
  Extension extend(geometry::Point target, const geometry::CollisionChecker& known);
  // The same step, but a blocked motion adds nothing and only reports its contact, for a
  // planner that handles contacts itself.
  Extension step_towards(geometry::Point target, const geometry::CollisionChecker& known);
  // Applies the tree's BlockedExtension to a step that met an obstacle.
  void settle_blocked(const Extension& blocked, const geometry::CollisionChecker& known);

  bool reached_goal() const { return goal_node_.has_value(); }
  // Start to goal; only once the goal is reached.
  std::vector<geometry::Point> path() const;

  const RrtTree& tree() const { return tree_; }

 private:
  std::size_t add(geometry::Point point, std::size_t parent, const geometry::CollisionChecker& known);

  geometry::Point goal_;
  double step_;
  BlockedExtension blocked_;
  geometry::ObstacleScope scope_;
  RrtTree tree_;
  std::optional<std::size_t> goal_node_;
};

}  // namespace replan::planners
