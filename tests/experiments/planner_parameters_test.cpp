#include "experiments/scenario/planner_parameters.h"

#include <catch2/catch.hpp>

#include "experiments/scenario/scenario_error.h"

using namespace replan::experiments;
using replan::planners::PlannerDescription;

namespace {

PlannerDescription described_planner() {
  return {"probe", "", {{"bias", 0.05, 0, 1, false, "goal bias"}, {"forest", 25, 1, 100, true, "trees kept"}}, nullptr};
}

Scenario with_settings(replan::experiments::PlannerParameters settings) {
  Scenario scenario;
  scenario.source = "s.toml";
  scenario.planner_parameters["probe"] = std::move(settings);
  return scenario;
}

}  // namespace

TEST_CASE("declared defaults fill what the scenario leaves out", "[parameters]") {
  Scenario scenario;
  const auto values = resolve_planner_parameters(scenario, described_planner());
  CHECK(values.at("bias") == 0.05);
  CHECK(values.at("forest") == 25);
  const auto set = resolve_planner_parameters(with_settings({{"forest", {std::int64_t{5}, 7}}}), described_planner());
  CHECK(set.at("forest") == 5);
  CHECK(set.at("bias") == 0.05);
}

TEST_CASE("bad planner settings name the file and line", "[parameters]") {
  const auto planner = described_planner();
  CHECK_THROWS_WITH(resolve_planner_parameters(with_settings({{"bais", {0.1, 4}}}), planner),
                    "s.toml:4: planner 'probe' has no parameter 'bais'; did you mean 'bias'?");
  CHECK_THROWS_WITH(resolve_planner_parameters(with_settings({{"forest", {2.5, 6}}}), planner),
                    "s.toml:6: parameter 'forest' must be an integer");
  CHECK_THROWS_WITH(resolve_planner_parameters(with_settings({{"bias", {1.5, 3}}}), planner),
                    "s.toml:3: parameter 'bias' must lie in [0, 1]");
  CHECK_THROWS_WITH(resolve_planner_parameters(with_settings({{"bias", {std::string("x"), 2}}}), planner),
                    "s.toml:2: parameter 'bias' must be a number");
}

TEST_CASE("a table for an unregistered planner is refused", "[parameters]") {
  // "probe" is not in the catalogue.
  CHECK_THROWS_AS(check_planner_names(with_settings({{"bias", {0.1, 9}}})), ScenarioError);
  Scenario fine;
  fine.planner_parameters["rrt-connect"] = {};
  CHECK_NOTHROW(check_planner_names(fine));
}
