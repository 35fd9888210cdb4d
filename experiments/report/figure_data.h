// The small whitespace-separated data files the gnuplot scripts of experiments/report/plots/
// read: a sweep's time and success rate per planner against the swept count, ours beside
// the thesis's, and the times to goal of every successful run of a scenario for its box
// plot. Planners come in the order of the thesis's figures' legend, so each keeps its
// colour from figure to figure.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"
#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {

// Scenarios named BASE-N (N a whole number), as a sweep file names them, at least two
// of them: sweep-moving-map1-10 to -50 are the sweep "sweep-moving-map1".
struct SweepFamily {
  std::string name;                                  // BASE
  std::vector<std::pair<int, std::string>> members;  // (N, scenario), by N
  std::string axis_label;                            // what N counts
};

// The sweeps among the summary's scenarios. The axis label names the one scenario key
// the manifest shows varying across a sweep ("number of moving obstacles" for
// moving.count), or says "swept value" when the manifest does not tell.
std::vector<SweepFamily> sweep_families(const Summary& summary, const std::optional<Manifest>& manifest);

// The planners of `scenarios` in the figures' order: the thesis's legend first, then the
// others by name.
std::vector<std::string> figure_planner_order(const Summary& summary, const std::vector<std::string>& scenarios);

// The linetype of a planner in experiments/report/plots/style.gp: 1 to 6 for the thesis's
// planners, in its legend's order, 7 and on for the others.
int planner_style(const std::string& planner, const std::vector<std::string>& order);
// Those of every planner, space-separated: the scripts' `styles` variable.
std::string planner_styles_text(const std::vector<std::string>& planners);

// One block per planner (two blank lines apart, for gnuplot's `index`), headed by a line of
// column names whose second is the planner's name; a row per count: count, our mean time,
// the low and high ends of its 95 % interval, our success rate, the thesis's mean time and
// success rate ("NaN" where unknown).
void write_sweep_data(const Summary& summary, const SweepFamily& sweep, const ThesisReference* thesis,
                      const std::vector<std::string>& planners, const std::filesystem::path& file);

// `times`: one block per planner of the times to goal of its successful runs, one a line
// (a lone "NaN" when none succeeded). `means`: a line per planner: its position from 1,
// its name, our mean time and the thesis's ("NaN" where unknown).
void write_time_data(const std::vector<RunResult>& runs, const Summary& summary, const std::string& scenario,
                     const ThesisReference* thesis, const std::vector<std::string>& planners,
                     const std::filesystem::path& times, const std::filesystem::path& means);

}  // namespace replan::experiments
