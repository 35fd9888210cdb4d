// The thesis's EXTEND (§4.2, point 2): grow a tree towards a target; if the straight
// motion is blocked, add the midpoint between the nearest node and the first contact
// instead, so that most samples still add a node.
#pragma once

#include <cstddef>

#include "geometry/collision/collision_checker.h"
#include "planners/core/rrt_tree.h"

namespace replan::planners {

enum class ExtendResult {
  reached,   // the target itself was added (or was already the nearest node)
  advanced,  // the midpoint towards the first contact was added
  trapped,   // nothing was added
};

struct Extension {
  ExtendResult result = ExtendResult::trapped;
  std::size_t node = 0;  // the node added or reached; meaningless when trapped
};

// One look-up and one or two collision checks. The contact point is a rounded
// construction, so the motion to the midpoint is certified by a check of its own.
Extension extend(RrtTree& tree, geometry::Point target, const geometry::CollisionChecker& known,
                 geometry::ObstacleScope scope = geometry::ObstacleScope::static_and_moving);

}  // namespace replan::planners
