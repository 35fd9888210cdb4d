#include "experiments/runner/cell_identity.h"

#include <exception>
#include <filesystem>
#include <system_error>

#include "experiments/runner/input_fingerprint.h"
#include "experiments/scenario/planner_parameters.h"
#include "experiments/scenario/scenario_keys.h"
#include "geometry/base/number_text.h"

namespace replan::experiments {
namespace {

// The keys whose text is not what decides a run: the name, the number of runs, and the
// files, which enter by place and content instead.
bool decides_by_text(std::string_view key) {
  return key != "name" && key != "runs" && key != "map" && key != "moving.positions";
}

std::string file_identity(const std::filesystem::path& file) {
  std::error_code error;
  const std::filesystem::path place = std::filesystem::weakly_canonical(file, error);
  return (error ? file.string() : place.string()) + " " + input_fingerprint(file);
}

}  // namespace

std::string cell_identity(const Scenario& scenario, const planners::PlannerDescription& planner) {
  std::string identity = planner.name + "\n";
  for (const ScenarioKey& key : scenario_keys()) {
    if (!decides_by_text(key.name)) continue;
    if (const std::optional<std::string> text = key.value_text(scenario)) {
      identity += std::string(key.name) + "=" + *text + "\n";
    }
  }
  identity += "map=" + (scenario.map.empty() ? std::string() : file_identity(scenario.map)) + "\n";
  if (scenario.moving.positions) identity += "moving.positions=" + file_identity(*scenario.moving.positions) + "\n";
  try {
    for (const auto& [name, value] : resolve_planner_parameters(scenario, planner)) {
      identity += "planner." + name + "=" + number_text(value) + "\n";
    }
  } catch (const std::exception&) {
    // Its runs fail with this scenario's own message: the cell stands alone.
    identity += "unresolved=" + scenario.source.string() + "\n";
  }
  return identity;
}

}  // namespace replan::experiments
