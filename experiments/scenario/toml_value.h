// A single TOML value as a scenario value; shared by the readers of scenario files and
// manifests. Included by .cpp files only, so toml++ stays out of every other header.
#pragma once

#include <toml++/toml.h>

#include <optional>

#include "experiments/scenario/scenario_keys.h"

namespace replan::experiments {

// A boolean, integer, float or string; nullopt for tables, arrays and dates.
std::optional<ScenarioValue> single_value(const toml::node& node);

}  // namespace replan::experiments
