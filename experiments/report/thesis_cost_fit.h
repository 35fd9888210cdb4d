// The thesis's machine as a cost model: how many of its seconds a grid cell walked, a
// rectangle tested and a point visited cost, fitted to tables 4.1 to 4.5. Each row of the
// thesis (a planner in a setting and map) gives its C.C., N.N. and mean time T; our runs of
// the same planner and setting give the primitive work per check and per look-up. The
// model takes the thesis's planner to have worked for the whole of T:
//
//   T = C.C. * (cells/check * c_cell + rectangles/check * c_rect) + N.N. * points/look-up * c_point
//
// and the constants are the non-negative least squares over the rows of the relative
// error (T - model) / T, so a 6 s row weighs as much as a 69 s one. The thesis preset
// (experiments/scenario/conditions.h) uses the constants fitted on today's runs.
#pragma once

#include <array>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/report/report_thesis.h"
#include "experiments/runner/column_dictionary.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {

struct CostFitRow {
  std::string scenario, planner;
  int map = 0;
  double thesis_checks = 0, thesis_lookups = 0, thesis_time = 0;
  double our_checks = 0, our_lookups = 0;  // means over our finished runs
  double cells_per_check = 0, rectangles_per_check = 0, points_per_lookup = 0;
  double model_time = 0;  // the fitted model's T
};

struct CostFit {
  // Thesis-machine seconds per cell walked, rectangle tested, point visited.
  std::array<double, 3> seconds_per{};
  std::vector<CostFitRow> rows;
};

// The x >= 0 minimising sum_i ((y_i - a_i . x) / y_i)^2: every subset of the constants
// left free, the others 0, solved by the normal equations, the best feasible one kept.
// Rows with y_i <= 0 are ignored. Throws std::invalid_argument when no row is usable.
std::array<double, 3> fit_relative_nonnegative(const std::vector<std::array<double, 3>>& a,
                                               const std::vector<double>& y);

// The rows of the thesis's five tables whose scenario and planner our runs hold with their
// primitive work counted; empty constants and no rows when there are none.
CostFit fit_thesis_costs(const std::vector<RunResult>& runs, const ThesisReference& thesis);

// thesis-cost-fit.csv (one row per thesis row) and thesis-cost-fit.md (the constants, the
// rows, and per map and counter the thesis's rate beside the model's) in `folder`.
void write_cost_fit(const CostFit& fit, const std::filesystem::path& folder);

// The thesis's checks or look-ups per second on one map (its counts over its times, summed
// over the map's rows) beside the model's (the same counts over the model's times), and the
// root mean square of the map's relative residuals of T.
struct CostFitRate {
  int map = 0;
  std::string counter;  // "C.C." or "N.N."
  double thesis_per_second = 0, model_per_second = 0, rms_residual = 0;
};
std::vector<CostFitRate> cost_fit_rates(const CostFit& fit);

// The rates as a markdown table; with the constants, as a section of summary.md; and as
// the paper's table (table:cost-fit).
void write_cost_fit_rates_markdown(const CostFit& fit, std::ostream& out);
void write_cost_fit_summary(const CostFit& fit, std::ostream& out);
void write_cost_fit_latex(const CostFit& fit, const std::filesystem::path& file);

// thesis-cost-fit.csv's columns, for COLUMNS.md.
inline constexpr const char* cost_fit_file_description =
    "One row per row of the thesis's tables 4.1 to 4.5 that these runs hold, written by `replan report`: the fit of "
    "the thesis's machine (thesis-cost-fit.md gives its constants and residuals per map and counter).";
const std::vector<ColumnEntry>& cost_fit_file_dictionary();

}  // namespace replan::experiments
