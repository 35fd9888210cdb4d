// `replan survivability SCENARIO... --out DIR`: each dynamic scenario's difficulty apart
// from any planner (sim/survivability.h), as DIR/survivability.csv (one row per place),
// DIR/survivability.md (per scenario: the share of places touched within the horizon and
// the median survival) and the survival curves in DIR/figures/survivability.{svg,pdf}.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/sim/survivability.h"

namespace replan::experiments {

struct SurvivabilityOptions {
  std::vector<std::filesystem::path> scenario_files;  // every scenario of a sweep file counts
  std::filesystem::path out;
  std::filesystem::path plots;  // the gnuplot scripts (experiments/report/plots/)
  SurvivalOptions survival;
};

struct ScenarioSurvival {
  std::string scenario;
  std::vector<Survival> places;
  // The share of places a moving obstacle touched within the horizon.
  double touched_share() const;
  // The median time to the first touch, places never touched counting as longer than any;
  // nullopt when at most half of them were touched.
  std::optional<double> median_seconds() const;
};

// Scenarios without moving obstacles are left out. Throws ScenarioError for a bad
// scenario, std::runtime_error when gnuplot is missing or fails.
std::vector<ScenarioSurvival> write_survivability(const SurvivabilityOptions& options, std::ostream& summary);

}  // namespace replan::experiments
