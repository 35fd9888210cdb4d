// The interface every planner implements (one planner, one class, as in OMPL). The run
// loop calls plan() once a tick with what the robot knows and a budget, then moves the
// robot along path() if may_advance() says so.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "geometry/base/random.h"
#include "geometry/nearest/nearest_neighbors.h"
#include "planners/core/budget.h"
#include "planners/core/path.h"
#include "planners/core/planning_context.h"

namespace replan::planners {

// Parameter values by name, already checked against the planner's declarations.
using ParameterValues = std::map<std::string, double, std::less<>>;

// What every planner is built from; make_planner (planners/catalogue/make_planner.h) is the
// one place that builds it.
struct PlannerSetup {
  geometry::NearestNeighborsKind nearest_neighbors;
  geometry::LookupCounter& lookups;  // the run's N.N. counter, shared by all indices
  Random random;                     // the planner's own stream
  ParameterValues parameters;        // every declared parameter, defaults filled in, checked
};

class Planner {
 public:
  virtual ~Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  // Works until the budget is exhausted or nothing is left to do this tick.
  virtual void plan(const PlanningContext& context, const Budget& budget) = 0;
  // The -adv / -noadv distinction of thesis §4.2: may the robot follow path() now?
  virtual bool may_advance() const = 0;
  // The planner's search trees as segments, for pictures; empty for tree-less planners.
  virtual void append_tree_edges(std::vector<geometry::Segment>& out) const = 0;

  // The robot's position first.
  const Path& path() const { return path_; }
  // Moves the robot `distance` along the path; returns the polyline it drives. A safety
  // layer (planners/safety/) overrides it to choose a step of its own.
  virtual std::vector<geometry::Point> advance_robot(double distance) { return path_.advance(distance); }
  // How many times the planner started a search from scratch.
  std::uint64_t restarts() const { return restarts_; }

 protected:
  Planner() = default;

  Path path_;
  std::uint64_t restarts_ = 0;
};

}  // namespace replan::planners
