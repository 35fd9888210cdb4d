#include "support/fixed_problem.h"

namespace replan::testing {

std::unique_ptr<planners::Planner> make_planner(const planners::PlannerDescription& planner,
                                                geometry::LookupCounter& lookups, std::uint64_t seed,
                                                const planners::ParameterValues& overrides) {
  return planners::make_planner(planner, Random::stream({0xf1fed, seed}), lookups, overrides);
}

bool plan_until_path(planners::Planner& planner, const planners::PlanningContext& context,
                     const geometry::LookupCounter& lookups, int ticks, double work_per_tick) {
  for (int tick = 0; tick < ticks; ++tick) {
    planner.plan(context, planners::Budget::of_work(work_per_tick, context.known, lookups));
    const planners::Path& path = planner.path();
    if (path.size() >= 2 && path.front() == context.robot && path.back() == context.goal) return true;
  }
  return false;
}

}  // namespace replan::testing
