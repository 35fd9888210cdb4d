// A planner on a fixed problem, the robot held still: built from its description with a
// seed of its own, then planned tick by tick until it offers a path to the goal.
#pragma once

#include <cstdint>
#include <memory>

#include "planners/catalogue/make_planner.h"
#include "planners/catalogue/planner_catalogue.h"

namespace replan::testing {

// planners::make_planner with the tests' stream for `seed`.
std::unique_ptr<planners::Planner> make_planner(const planners::PlannerDescription& planner,
                                                geometry::LookupCounter& lookups, std::uint64_t seed,
                                                const planners::ParameterValues& overrides = {});

// A planner as its own class, for tests that look inside it.
template <typename PlannerType>
std::unique_ptr<PlannerType> planner_as(std::unique_ptr<planners::Planner> planner) {
  return std::unique_ptr<PlannerType>(&dynamic_cast<PlannerType&>(*planner.release()));
}

// Calls plan() with `work_per_tick` until the path runs from the robot to the goal, at most
// `ticks` times; returns whether it does.
bool plan_until_path(planners::Planner& planner, const planners::PlanningContext& context,
                     const geometry::LookupCounter& lookups, int ticks = 1000, double work_per_tick = 2000);

}  // namespace replan::testing
