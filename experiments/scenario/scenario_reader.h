// Reads scenario files (TOML). Every key is optional and listed, with its default and
// meaning, by scenario_keys.h (`replan show-defaults` prints them as a file):
//
//   name = "dynamic-map1"                # default: the file's name without .toml
//   map = "../maps/office.rmap"          # files are relative to the scenario file
//   environment = "dynamic"
//   robot_speed = 150                    # and the other top-level keys
//   [moving]                             # the moving obstacles
//   count = 30
//   positions = "../maps/office-dynamic.moving.txt"
//   [planners.NAME]                      # a planner's parameters, kept with their lines
//   parameter = 0.4                      # for the planner catalogue to check
//   [sweep]                              # one scenario per value, named NAME-VALUE
//   key = "moving.count"
//   values = [10, 20, 30, 40, 50]
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "experiments/scenario/scenario.h"

namespace replan::experiments {

// One scenario, or one per value of a [sweep]. File names in the scenarios are resolved
// against the scenario file's folder and are checked to exist. Throws ScenarioError naming
// the file and line of the first problem: bad TOML, an unknown key, a value of the wrong
// type or out of range, a missing file, keys that contradict each other. `conditions` (an
// experiment file's) is the preset a file that chooses none runs under; unset, "today".
std::vector<Scenario> read_scenarios(const std::filesystem::path& file,
                                     std::optional<Conditions> conditions = std::nullopt);

}  // namespace replan::experiments
