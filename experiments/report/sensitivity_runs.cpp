#include "experiments/report/sensitivity_runs.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "experiments/scenario/scenario_keys.h"
#include "geometry/base/parse_decimal.h"

namespace replan::experiments {

namespace {

struct SettingAlias {
  std::string_view setting;
  std::string_view alias;
};
constexpr std::array setting_aliases = {SettingAlias{"dynamic-map1", "sweep-moving-map1-30"}};

}  // namespace

std::optional<SensitivityPoint> sensitivity_point(const std::string& scenario) {
  const std::size_t at = scenario.find('@');
  if (at == std::string::npos) return std::nullopt;
  const auto fail = [&](const std::string& problem) -> std::runtime_error {
    return std::runtime_error("scenario '" + scenario + "': " + problem +
                              " (a sensitivity run is named SETTING@KEY-VALUE)");
  };
  // Scenario keys hold no '-', so the first one after '@' ends the key.
  const std::size_t dash = scenario.find('-', at);
  if (at == 0) throw fail("no setting before '@'");
  if (dash == std::string::npos) throw fail("no '-' between the key and its value");
  SensitivityPoint point{scenario.substr(0, at), scenario.substr(at + 1, dash - at - 1), scenario.substr(dash + 1), 0};
  if (!find_scenario_key(point.key)) throw fail("'" + point.key + "' is not a scenario key");
  const ParsedDecimal value = parse_finite_decimal(point.value_text);
  if (!value.value) throw fail(value.problem);
  point.value = *value.value;
  return point;
}

std::vector<SensitivitySweep> sensitivity_sweeps(const std::vector<RunResult>& runs) {
  std::map<std::string, SensitivitySweep> by_key;
  for (const RunResult& run : runs) {
    const std::optional<SensitivityPoint> point = sensitivity_point(run.record.scenario);
    if (!point) continue;
    SensitivitySweep& sweep = by_key[point->key];
    sweep.key = point->key;
    if (std::ranges::find(sweep.settings, point->setting) == sweep.settings.end()) {
      sweep.settings.push_back(point->setting);
    }
    auto value = std::ranges::find(sweep.values, point->value, &SensitivityValue::value);
    if (value == sweep.values.end()) {
      sweep.values.push_back({point->value_text, point->value, {}});
      value = std::prev(sweep.values.end());
    }
    RunResult renamed = run;
    renamed.record.scenario = point->setting;
    value->runs.push_back(std::move(renamed));
  }
  std::vector<SensitivitySweep> sweeps;
  for (auto& [key, sweep] : by_key) {
    std::ranges::sort(sweep.settings);
    std::ranges::sort(sweep.values, {}, &SensitivityValue::value);
    sweeps.push_back(std::move(sweep));
  }
  return sweeps;
}

std::vector<RunResult> with_setting_aliases(const std::vector<RunResult>& runs) {
  std::vector<RunResult> all = runs;
  for (const RunResult& run : runs) {
    for (const SettingAlias& alias : setting_aliases) {
      if (run.record.scenario != alias.setting) continue;
      RunResult copy = run;
      copy.record.scenario = alias.alias;
      all.push_back(std::move(copy));
    }
  }
  return all;
}

std::vector<std::string> settings_with_aliases(const std::vector<std::string>& settings) {
  std::vector<std::string> all = settings;
  for (const std::string& setting : settings) {
    for (const SettingAlias& alias : setting_aliases) {
      if (setting == alias.setting) all.emplace_back(alias.alias);
    }
  }
  return all;
}

}  // namespace replan::experiments
