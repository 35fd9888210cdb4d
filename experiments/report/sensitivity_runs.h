// The runs of a sensitivity sweep, told apart by their scenario's name SETTING@KEY-VALUE
// (data/scenarios/sensitivity/): the thesis's setting the runs stand for (a name of
// claims.toml's `settings`), the scenario key varied and its value. Every other key is at
// its default, so each value's runs are that setting with one thing changed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {

struct SensitivityPoint {
  std::string setting;     // dynamic-map1, sweep-moving-map1-50, ...
  std::string key;         // a scenario key: work_per_tick, robot_speed, ...
  std::string value_text;  // as the scenario's name writes it
  double value = 0;
};

// nullopt for a name without '@' (not a sensitivity run). Throws std::runtime_error naming
// the scenario when the part after '@' is not a scenario key, '-' and a finite number.
std::optional<SensitivityPoint> sensitivity_point(const std::string& scenario);

// One value of a key and its runs, each renamed to the setting it stands for.
struct SensitivityValue {
  std::string text;
  double value = 0;
  std::vector<RunResult> runs;
};

// Every value a key takes among the runs, smallest first, with the settings it was varied in.
struct SensitivitySweep {
  std::string key;
  std::vector<std::string> settings;  // by name
  std::vector<SensitivityValue> values;
};

// The sweeps among the runs, by key name; runs of other scenarios are left out.
std::vector<SensitivitySweep> sensitivity_sweeps(const std::vector<RunResult>& runs);

// The runs and, for a setting that is also another's name, their copies under it: the
// thesis's sweep at 30 moving obstacles is its dynamic map 1 (table 4.1 and figure 4.6
// show the same runs), so claims about sweep-moving-map1-30 are decided on dynamic-map1's.
std::vector<RunResult> with_setting_aliases(const std::vector<RunResult>& runs);

// The settings a claim may name once the aliases are added.
std::vector<std::string> settings_with_aliases(const std::vector<std::string>& settings);

}  // namespace replan::experiments
