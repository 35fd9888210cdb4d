#include "experiments/report/figure_data.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string_view>

#include "geometry/base/number_text.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

// The thesis's figures 4.6 and 4.7 list the planners in this order.
constexpr std::array<std::string_view, 6> thesis_legend{"multistage",  "drrt-noadv", "drrt-adv",
                                                        "mprrt-noadv", "mprrt-adv",  "rrt-epn"};

// Human words for the keys a sweep usually varies.
std::string axis_words(const std::string& key) {
  if (key == "moving.count") return "number of moving obstacles";
  return key;
}

std::string data_number(const std::optional<double>& value) { return value ? number_text(*value) : "NaN"; }

std::optional<int> whole_number(std::string_view text) {
  if (text.empty() || text.size() > 9 || !std::ranges::all_of(text, [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  return std::stoi(std::string(text));
}

const ThesisRow* find_thesis_row(const std::optional<ThesisResults>& results, const std::string& planner) {
  if (!results) return nullptr;
  const auto found = std::ranges::find(results->rows, planner, &ThesisRow::planner);
  return found == results->rows.end() ? nullptr : &*found;
}

std::optional<ThesisResults> thesis_results(const ThesisReference* thesis, const std::string& scenario) {
  return thesis ? thesis->for_scenario(scenario) : std::nullopt;
}

// The one key the manifest gives different values in the sweep's scenarios, if any.
std::optional<std::string> varying_key(const SweepFamily& sweep, const Manifest& manifest) {
  std::map<std::string, std::set<std::string>> values;
  for (const auto& [count, scenario] : sweep.members) {
    const auto found = manifest.scenarios.find(scenario);
    if (found == manifest.scenarios.end()) return std::nullopt;
    for (const auto& [key, value] : found->second.keys) values[key].insert(value);
  }
  std::optional<std::string> varying;
  for (const auto& [key, seen] : values) {
    if (key == "name" || seen.size() < 2) continue;
    if (varying) return std::nullopt;
    varying = key;
  }
  return varying;
}

void check_written(std::ofstream& out, const fs::path& file) {
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace

std::vector<SweepFamily> sweep_families(const Summary& summary, const std::optional<Manifest>& manifest) {
  std::map<std::string, SweepFamily> families;
  std::set<std::string> seen;
  for (const PlannerSummary& planner : summary.planners) {
    if (!seen.insert(planner.scenario).second) continue;
    const std::size_t dash = planner.scenario.rfind('-');
    if (dash == std::string::npos || dash == 0) continue;
    const std::optional<int> count = whole_number(std::string_view(planner.scenario).substr(dash + 1));
    if (!count) continue;
    SweepFamily& family = families[planner.scenario.substr(0, dash)];
    family.members.emplace_back(*count, planner.scenario);
  }
  std::vector<SweepFamily> sweeps;
  for (auto& [name, family] : families) {
    if (family.members.size() < 2) continue;
    family.name = name;
    std::ranges::sort(family.members);
    const std::optional<std::string> key = manifest ? varying_key(family, *manifest) : std::nullopt;
    family.axis_label = key ? axis_words(*key) : "swept value";
    sweeps.push_back(std::move(family));
  }
  return sweeps;
}

std::vector<std::string> figure_planner_order(const Summary& summary, const std::vector<std::string>& scenarios) {
  std::set<std::string> present;
  for (const PlannerSummary& planner : summary.planners) {
    if (std::ranges::find(scenarios, planner.scenario) != scenarios.end()) present.insert(planner.planner);
  }
  std::vector<std::string> order;
  for (const std::string_view planner : thesis_legend) {
    if (present.erase(std::string(planner)) > 0) order.emplace_back(planner);
  }
  order.insert(order.end(), present.begin(), present.end());  // a std::set: by name
  return order;
}

int planner_style(const std::string& planner, const std::vector<std::string>& order) {
  if (const auto found = std::ranges::find(thesis_legend, planner); found != thesis_legend.end()) {
    return static_cast<int>(found - thesis_legend.begin()) + 1;
  }
  int others = 0;
  for (const std::string& name : order) {
    if (std::ranges::find(thesis_legend, name) != thesis_legend.end()) continue;
    ++others;
    if (name == planner) break;
  }
  return static_cast<int>(thesis_legend.size()) + others;
}

std::string planner_styles_text(const std::vector<std::string>& planners) {
  std::string text;
  for (const std::string& planner : planners) {
    text += (text.empty() ? "" : " ") + std::to_string(planner_style(planner, planners));
  }
  return text;
}

void write_sweep_data(const Summary& summary, const SweepFamily& sweep, const ThesisReference* thesis,
                      const std::vector<std::string>& planners, const fs::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "# Sweep " << sweep.name << " (" << sweep.axis_label
      << "), written by replan figures from runs.csv: one block per planner.\n";
  bool first = true;
  for (const std::string& planner : planners) {
    if (!first) out << "\n\n";
    first = false;
    out << "count \"" << planner << "\" time_ci_low time_ci_high success_rate thesis_time thesis_success_rate\n";
    for (const auto& [count, scenario] : sweep.members) {
      const PlannerSummary* ours = find_summary(summary, scenario, planner);
      const std::optional<ThesisResults> results = thesis_results(thesis, scenario);
      const ThesisRow* theirs = find_thesis_row(results, planner);
      std::optional<double> low;
      std::optional<double> high;
      if (ours && ours->time_interval) {
        low = ours->time_interval->low;
        high = ours->time_interval->high;
      }
      out << count << ' ' << data_number(ours ? ours->time_mean : std::nullopt) << ' ' << data_number(low) << ' '
          << data_number(high) << ' ' << data_number(ours ? ours->success_rate() : std::nullopt) << ' '
          << data_number(theirs ? theirs->time_mean : std::nullopt) << ' '
          << data_number(theirs ? theirs->success_rate : std::nullopt) << '\n';
    }
  }
  check_written(out, file);
}

void write_time_data(const std::vector<RunResult>& runs, const Summary& summary, const std::string& scenario,
                     const ThesisReference* thesis, const std::vector<std::string>& planners, const fs::path& times,
                     const fs::path& means) {
  std::ofstream times_out(times, std::ios::binary | std::ios::trunc);
  std::ofstream means_out(means, std::ios::binary | std::ios::trunc);
  times_out << "# Times to goal [s] of the successful runs in " << scenario
            << ", written by replan figures from runs.csv: one block per planner.\n";
  means_out << "# position planner our_mean_time thesis_mean_time, in " << scenario << "\n";
  const std::optional<ThesisResults> results = thesis_results(thesis, scenario);
  for (std::size_t i = 0; i < planners.size(); ++i) {
    if (i > 0) times_out << "\n\n";
    times_out << "# " << planners[i] << '\n';
    std::size_t successes = 0;
    for (const RunResult& result : runs) {
      const RunRecord& run = result.record;
      if (run.scenario != scenario || run.planner != planners[i] || !result.ok() || !run.success) continue;
      times_out << number_text(*run.time_to_goal) << '\n';
      ++successes;
    }
    // gnuplot's `index` counts blocks by their data lines; an empty block would shift the rest.
    if (successes == 0) times_out << "NaN\n";
    const PlannerSummary* ours = find_summary(summary, scenario, planners[i]);
    const ThesisRow* theirs = find_thesis_row(results, planners[i]);
    means_out << i + 1 << " \"" << planners[i] << "\" " << data_number(ours ? ours->time_mean : std::nullopt) << ' '
              << data_number(theirs ? theirs->time_mean : std::nullopt) << '\n';
  }
  check_written(times_out, times);
  check_written(means_out, means);
}

}  // namespace replan::experiments
