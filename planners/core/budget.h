// How long a planner may work in one tick: the termination condition of OMPL, as a value.
//
// In work mode (the default, deterministic) the budget counts collision checks and
// nearest-neighbour look-ups, read from the counters the planner must use anyway, so a run
// is bit-identical from its seed on any machine and under any load. In wall-clock mode it is
// a deadline, as in the thesis's real-time experiments.
#pragma once

#include <chrono>
#include <cstdint>

#include "geometry/collision/collision_checker.h"
#include "geometry/nearest/nearest_neighbors.h"

namespace replan::planners {

// What each counted thing weighs. Today's weights: collision checks and look-ups cost about
// the same in replan (~0.1-1 us each on the thesis's maps), so both weigh one unit and their
// primitive work nothing. The thesis's conditions (experiments/scenario/conditions.h) weigh
// the primitive work instead: cells walked, rectangles tested, points visited.
struct WorkWeights {
  double collision_check = 1;
  double lookup = 1;
  double cell_walked = 0;
  double rectangle_tested = 0;  // static and moving alike
  double point_visited = 0;
};

class Budget {
 public:
  // A budget of `work_units`, counted from the counters' values now.
  static Budget of_work(double work_units, const geometry::CollisionChecker& checker,
                        const geometry::LookupCounter& lookups, WorkWeights weights = {});
  // A budget that ends `duration` after now.
  static Budget of_wall_clock(std::chrono::steady_clock::duration duration);

  bool exhausted() const;
  // The work spent so far (work mode) or the seconds elapsed (wall-clock mode).
  double spent() const;

 private:
  Budget() = default;

  bool counts_work_ = true;
  double work_units_ = 0;
  WorkWeights weights_;
  const geometry::CollisionChecker* checker_ = nullptr;
  const geometry::LookupCounter* lookups_ = nullptr;
  std::uint64_t checks_at_start_ = 0;
  std::uint64_t lookups_at_start_ = 0;
  geometry::CollisionWork work_at_start_;
  std::uint64_t points_at_start_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point deadline_;
};

}  // namespace replan::planners
