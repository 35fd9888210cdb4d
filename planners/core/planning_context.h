// What a planner may see in one tick. Everything about obstacles comes through `known`,
// which counts every question (C.C.); a planner never sees the true world.
#pragma once

#include "geometry/collision/collision_checker.h"
#include "geometry/exact/primitives.h"
#include "planners/core/world_changes.h"

namespace replan::planners {

struct PlanningContext {
  geometry::Point robot;
  geometry::Point goal;
  const geometry::CollisionChecker& known;
  const WorldChanges& changes;
  double now = 0;  // simulated seconds since the start
};

}  // namespace replan::planners
