#include "planners/core/budget.h"

namespace replan::planners {

Budget Budget::of_work(double work_units, const geometry::CollisionChecker& checker,
                       const geometry::LookupCounter& lookups, WorkWeights weights) {
  Budget budget;
  budget.counts_work_ = true;
  budget.work_units_ = work_units;
  budget.weights_ = weights;
  budget.checker_ = &checker;
  budget.lookups_ = &lookups;
  budget.checks_at_start_ = checker.collision_checks();
  budget.lookups_at_start_ = lookups.lookups;
  budget.work_at_start_ = checker.collision_work();
  budget.points_at_start_ = lookups.points_visited;
  return budget;
}

Budget Budget::of_wall_clock(std::chrono::steady_clock::duration duration) {
  Budget budget;
  budget.counts_work_ = false;
  budget.start_ = std::chrono::steady_clock::now();
  budget.deadline_ = budget.start_ + duration;
  return budget;
}

double Budget::spent() const {
  if (!counts_work_) return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const geometry::CollisionWork& work = checker_->collision_work();
  const std::uint64_t rectangles = work.static_rectangles_tested + work.moving_rectangles_tested -
                                   work_at_start_.static_rectangles_tested - work_at_start_.moving_rectangles_tested;
  // Today's zero weights add exact zeros, so its sums are those of checks and look-ups alone.
  return weights_.collision_check * static_cast<double>(checker_->collision_checks() - checks_at_start_) +
         weights_.cell_walked * static_cast<double>(work.cells_walked - work_at_start_.cells_walked) +
         weights_.rectangle_tested * static_cast<double>(rectangles) +
         weights_.lookup * static_cast<double>(lookups_->lookups - lookups_at_start_) +
         weights_.point_visited * static_cast<double>(lookups_->points_visited - points_at_start_);
}

bool Budget::exhausted() const {
  if (!counts_work_) return std::chrono::steady_clock::now() >= deadline_;
  return spent() >= work_units_;
}

}  // namespace replan::planners
