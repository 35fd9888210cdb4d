// Every key of a scenario file, in one table: its dotted name, what it means, how a value
// read from a file is checked and stored, and how the stored value is written back. The
// reader knows the valid keys only from here, and `replan show-defaults` prints this table,
// so a key is added in one place. Defaults are not repeated: they are read from Scenario{}.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/scenario/scenario.h"

namespace replan::experiments {

// A single value as a scenario file gives it (TOML's boolean, integer, float or string).
using ScenarioValue = decltype(ParameterSetting::value);

struct ScenarioKey {
  std::string_view name;     // dotted: "moving.count" is `count` in the [moving] table
  std::string_view meaning;  // one sentence, with the reason for the default
  // Checks `value` and stores it in the scenario; file names are resolved against
  // `directory`, the scenario file's. Returns the problem otherwise, worded to follow the
  // key's name: "must be a number, got a string".
  std::function<std::optional<std::string>(Scenario&, const ScenarioValue& value,
                                           const std::filesystem::path& directory)>
      assign;
  // The field's value as a TOML value; nullopt while it is unset (an optional field).
  std::function<std::optional<std::string>(const Scenario&)> value_text;
  // A value to show, commented out, for a key that is unset by default.
  std::string_view unset_example;
};

// Tables of a scenario file that hold no scenario keys: [planners.NAME] holds a planner's
// parameters, [sweep] expands the file into one scenario per value of one key.
inline constexpr std::string_view planners_table = "planners";
inline constexpr std::string_view sweep_table = "sweep";

const std::vector<ScenarioKey>& scenario_keys();
// nullptr if no key has that dotted name.
const ScenarioKey* find_scenario_key(std::string_view name);
// True if `name` is a table of keys, as "moving" is for "moving.count".
bool is_key_table(std::string_view name);

// A rule between keys that a scenario breaks: the keys involved and why.
struct ScenarioConflict {
  std::vector<std::string_view> keys;
  std::string problem;
};
std::optional<ScenarioConflict> find_conflict(const Scenario& scenario);

// A value as written in a scenario file: 30, 0.05, "dynamic", true.
std::string to_toml(const ScenarioValue& value);

}  // namespace replan::experiments
