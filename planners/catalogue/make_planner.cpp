#include "planners/catalogue/make_planner.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "planners/catalogue/planner_catalogue.h"
#include "planners/core/parameter_check.h"

namespace replan::planners {

std::unique_ptr<Planner> make_planner(const PlannerDescription& planner, Random random,
                                      geometry::LookupCounter& lookups, const ParameterValues& overrides,
                                      geometry::NearestNeighborsKind nearest_neighbors) {
  return planner.make(
      PlannerSetup{nearest_neighbors, lookups, std::move(random), checked_parameters(planner, overrides)});
}

const PlannerDescription& planner_named(std::string_view name) {
  if (const PlannerDescription* planner = find_planner(name)) return *planner;
  std::string problem = "no planner '" + std::string(name) + "'";
  if (const auto meant = closest_name(name, planner_names())) {
    problem += "; did you mean '" + *meant + "'?";
  } else {
    problem += " (`replan list-planners` lists them)";
  }
  throw std::invalid_argument(problem);
}

std::unique_ptr<Planner> make_planner(std::string_view name, Random random, geometry::LookupCounter& lookups,
                                      const ParameterValues& overrides,
                                      geometry::NearestNeighborsKind nearest_neighbors) {
  return make_planner(planner_named(name), std::move(random), lookups, overrides, nearest_neighbors);
}

}  // namespace replan::planners
