// The one way to build a planner: every declared parameter at its default, the overrides
// checked against the declarations (an unknown name, with a did-you-mean, a value out of
// range, a fraction for a whole number), then the planner's factory. The simulation, the
// benchmarks and the tests all build planners here, so no PlannerSetup is built elsewhere.
#pragma once

#include <memory>
#include <string_view>

#include "planners/core/planner_description.h"

namespace replan::planners {

// Throws std::invalid_argument naming the planner and the parameter for a bad override.
std::unique_ptr<Planner> make_planner(
    const PlannerDescription& planner, Random random, geometry::LookupCounter& lookups,
    const ParameterValues& overrides = {},
    geometry::NearestNeighborsKind nearest_neighbors = geometry::NearestNeighborsKind::logarithmic);

// The planner find_planner() gives that name; an unknown name throws std::invalid_argument
// with the registered name it likely means.
std::unique_ptr<Planner> make_planner(
    std::string_view name, Random random, geometry::LookupCounter& lookups, const ParameterValues& overrides = {},
    geometry::NearestNeighborsKind nearest_neighbors = geometry::NearestNeighborsKind::logarithmic);

// find_planner(), throwing std::invalid_argument ("no planner 'rtt'; did you mean 'rrt'?")
// where it gives nullptr.
const PlannerDescription& planner_named(std::string_view name);

}  // namespace replan::planners
