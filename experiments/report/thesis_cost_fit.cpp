#include "experiments/report/thesis_cost_fit.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <utility>

#include "experiments/report/report_format.h"
#include "geometry/base/csv.h"
#include "geometry/base/number_text.h"

namespace replan::experiments {
namespace {

constexpr std::size_t constants = 3;
using Vector = std::array<double, constants>;

// Solves the normal equations of the free constants (Gaussian elimination, partial
// pivoting); false when they are singular.
bool solve_free(const std::vector<Vector>& a, const std::vector<double>& y, unsigned free_mask, Vector& x) {
  std::array<std::size_t, constants> index{};
  std::size_t n = 0;
  for (std::size_t j = 0; j < constants; ++j) {
    if (free_mask & (1u << j)) index[n++] = j;
  }
  std::array<std::array<double, constants + 1>, constants> m{};
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(y[i] > 0)) continue;
    // Rows scaled by 1 / y: the relative error is (1 - a.x / y).
    for (std::size_t r = 0; r < n; ++r) {
      const double ar = a[i][index[r]] / y[i];
      for (std::size_t c = 0; c < n; ++c) m[r][c] += ar * a[i][index[c]] / y[i];
      m[r][n] += ar;
    }
  }
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t r = col + 1; r < n; ++r) {
      if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
    }
    if (!(std::abs(m[pivot][col]) > 0)) return false;
    std::swap(m[col], m[pivot]);
    for (std::size_t r = 0; r < n; ++r) {
      if (r == col) continue;
      const double factor = m[r][col] / m[col][col];
      for (std::size_t c = col; c <= n; ++c) m[r][c] -= factor * m[col][c];
    }
  }
  x = {};
  for (std::size_t r = 0; r < n; ++r) x[index[r]] = m[r][n] / m[r][r];
  return true;
}

double relative_squares(const std::vector<Vector>& a, const std::vector<double>& y, const Vector& x) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(y[i] > 0)) continue;
    double model = 0;
    for (std::size_t j = 0; j < constants; ++j) model += a[i][j] * x[j];
    sum += (1 - model / y[i]) * (1 - model / y[i]);
  }
  return sum;
}

std::string general(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

struct OurSums {
  double runs = 0, checks = 0, lookups = 0, cells = 0, rectangles = 0, points = 0;
};

}  // namespace

std::array<double, 3> fit_relative_nonnegative(const std::vector<std::array<double, 3>>& a,
                                               const std::vector<double>& y) {
  if (a.size() != y.size()) throw std::invalid_argument("fit_relative_nonnegative: rows and targets differ in count");
  bool usable = false;
  for (const double target : y) usable = usable || target > 0;
  if (!usable) throw std::invalid_argument("fit_relative_nonnegative: no row with a positive target");
  Vector best{};
  double best_squares = relative_squares(a, y, best);  // every constant 0
  for (unsigned mask = 1; mask < (1u << constants); ++mask) {
    Vector x{};
    if (!solve_free(a, y, mask, x)) continue;
    bool feasible = true;
    for (const double value : x) feasible = feasible && value >= 0;
    if (!feasible) continue;
    const double squares = relative_squares(a, y, x);
    if (squares < best_squares) {
      best_squares = squares;
      best = x;
    }
  }
  return best;
}

CostFit fit_thesis_costs(const std::vector<RunResult>& runs, const ThesisReference& thesis) {
  std::map<std::pair<std::string, std::string>, OurSums> ours;
  for (const RunResult& run : runs) {
    const RunRecord& r = run.record;
    if (!run.ok() || !r.cells_walked || !r.static_rectangles_tested || !r.moving_rectangles_tested ||
        !r.points_visited) {
      continue;
    }
    OurSums& sums = ours[{r.scenario, r.planner}];
    sums.runs += 1;
    sums.checks += static_cast<double>(r.collision_checks);
    sums.lookups += static_cast<double>(r.lookups);
    sums.cells += static_cast<double>(*r.cells_walked);
    sums.rectangles += static_cast<double>(*r.static_rectangles_tested + *r.moving_rectangles_tested);
    sums.points += static_cast<double>(*r.points_visited);
  }
  CostFit fit;
  std::vector<Vector> a;
  std::vector<double> y;
  for (const auto& [key, sums] : ours) {
    const std::optional<ThesisResults> results = thesis.for_scenario(key.first);
    if (!results || results->approximate) continue;
    for (const ThesisRow& row : results->rows) {
      if (row.planner != key.second || !row.collision_checks || !row.lookups || !row.time_mean) continue;
      CostFitRow out{key.first,
                     key.second,
                     results->map,
                     *row.collision_checks,
                     *row.lookups,
                     *row.time_mean,
                     sums.checks / sums.runs,
                     sums.lookups / sums.runs};
      out.cells_per_check = sums.checks > 0 ? sums.cells / sums.checks : 0;
      out.rectangles_per_check = sums.checks > 0 ? sums.rectangles / sums.checks : 0;
      out.points_per_lookup = sums.lookups > 0 ? sums.points / sums.lookups : 0;
      a.push_back({out.thesis_checks * out.cells_per_check, out.thesis_checks * out.rectangles_per_check,
                   out.thesis_lookups * out.points_per_lookup});
      y.push_back(out.thesis_time);
      fit.rows.push_back(std::move(out));
    }
  }
  if (fit.rows.empty()) return fit;
  fit.seconds_per = fit_relative_nonnegative(a, y);
  for (std::size_t i = 0; i < fit.rows.size(); ++i) {
    double model = 0;
    for (std::size_t j = 0; j < constants; ++j) model += a[i][j] * fit.seconds_per[j];
    fit.rows[i].model_time = model;
  }
  return fit;
}

const std::vector<ColumnEntry>& cost_fit_file_dictionary() {
  static const std::vector<ColumnEntry> columns{
      {"scenario", "", "our scenario reproducing the thesis's table"},
      {"planner", "", "our planner's name for the thesis's"},
      {"map", "", "the thesis's map, 1 or 2"},
      {"thesis_collision_checks", "count", "the thesis's C.C."},
      {"thesis_lookups", "count", "the thesis's N.N."},
      {"thesis_time", "seconds", "the thesis's mean time to the goal"},
      {"collision_checks_mean", "count", "our mean C.C. over the finished runs"},
      {"lookups_mean", "count", "our mean N.N. over the finished runs"},
      {"cells_per_check", "count", "our grid cells walked per collision check"},
      {"rectangles_per_check", "count", "our static and moving rectangles tested per collision check"},
      {"points_per_lookup", "count", "our points visited per look-up"},
      {"model_time", "seconds", "the fitted model's time for the thesis's C.C. and N.N."},
      {"relative_residual", "fraction", "(thesis_time - model_time) / thesis_time"},
  };
  return columns;
}

void write_cost_fit(const CostFit& fit, const std::filesystem::path& folder) {
  const std::filesystem::path csv_file = folder / "thesis-cost-fit.csv";
  std::ofstream csv(csv_file, std::ios::binary | std::ios::trunc);
  csv << csv_line({"scenario", "planner", "map", "thesis_collision_checks", "thesis_lookups", "thesis_time",
                   "collision_checks_mean", "lookups_mean", "cells_per_check", "rectangles_per_check",
                   "points_per_lookup", "model_time", "relative_residual"});
  for (const CostFitRow& row : fit.rows) {
    csv << csv_line({row.scenario, row.planner, std::to_string(row.map), number_text(row.thesis_checks),
                     number_text(row.thesis_lookups), number_text(row.thesis_time), number_text(row.our_checks),
                     number_text(row.our_lookups), number_text(row.cells_per_check),
                     number_text(row.rectangles_per_check), number_text(row.points_per_lookup),
                     number_text(row.model_time), number_text((row.thesis_time - row.model_time) / row.thesis_time)});
  }
  if (!csv.flush()) throw std::runtime_error(csv_file.string() + ": cannot be written");

  const std::filesystem::path md_file = folder / "thesis-cost-fit.md";
  std::ofstream md(md_file, std::ios::binary | std::ios::trunc);
  md << "# The thesis's machine, fitted\n\n"
     << "T = C.C. x (cells/check x c_cell + rectangles/check x c_rect) + N.N. x points/look-up x c_point, least "
        "squares of the relative error over the thesis's rows (tables 4.1 to 4.5), constants >= 0; the primitive "
        "work per check and per look-up is ours, from these runs.\n\n"
     << "| constant | microseconds |\n| --- | --- |\n"
     << "| c_cell (a grid cell walked) | " << general(fit.seconds_per[0] * 1e6) << " |\n"
     << "| c_rect (a rectangle tested) | " << general(fit.seconds_per[1] * 1e6) << " |\n"
     << "| c_point (a point visited) | " << general(fit.seconds_per[2] * 1e6) << " |\n\n"
     << "| scenario | planner | our C.C. | cells / check | rectangles / check | thesis C.C. | our N.N. | points / "
        "look-up | thesis N.N. | thesis T [s] | model T [s] | residual |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const CostFitRow& row : fit.rows) {
    md << "| " << row.scenario << " | " << row.planner << " | " << fixed(row.our_checks, 0) << " | "
       << fixed(row.cells_per_check, 1) << " | " << fixed(row.rectangles_per_check, 1) << " | "
       << fixed(row.thesis_checks, 0) << " | " << fixed(row.our_lookups, 0) << " | " << fixed(row.points_per_lookup, 1)
       << " | " << fixed(row.thesis_lookups, 0) << " | " << fixed(row.thesis_time, 2) << " | "
       << fixed(row.model_time, 2) << " | " << fixed(100 * (row.thesis_time - row.model_time) / row.thesis_time, 0)
       << " % |\n";
  }
  md << "\n";
  write_cost_fit_rates_markdown(fit, md);
  if (!md.flush()) throw std::runtime_error(md_file.string() + ": cannot be written");
}

std::vector<CostFitRate> cost_fit_rates(const CostFit& fit) {
  std::vector<CostFitRate> rates;
  for (const int map : {1, 2}) {
    double checks = 0, lookups = 0, time = 0, model = 0, squares = 0, rows = 0;
    for (const CostFitRow& row : fit.rows) {
      if (row.map != map) continue;
      checks += row.thesis_checks;
      lookups += row.thesis_lookups;
      time += row.thesis_time;
      model += row.model_time;
      const double residual = (row.thesis_time - row.model_time) / row.thesis_time;
      squares += residual * residual;
      rows += 1;
    }
    if (rows == 0) continue;
    const double rms = std::sqrt(squares / rows);
    for (const auto& [counter, count] : {std::pair{"C.C.", checks}, std::pair{"N.N.", lookups}}) {
      rates.push_back({map, counter, count / time, model > 0 ? count / model : 0, rms});
    }
  }
  return rates;
}

void write_cost_fit_rates_markdown(const CostFit& fit, std::ostream& out) {
  out << "Per map and counter: the thesis's rate (its C.C. or N.N. over its time, summed over the map's rows) "
         "beside the model's (the same counts over the model's time), and the root mean square of the relative "
         "residuals of T.\n\n"
      << "| map | counter | thesis per second | model per second | difference | RMS residual of T |\n"
      << "| --- | --- | --- | --- | --- | --- |\n";
  for (const CostFitRate& rate : cost_fit_rates(fit)) {
    const double difference = rate.thesis_per_second > 0
                                  ? 100 * (rate.model_per_second - rate.thesis_per_second) / rate.thesis_per_second
                                  : 0;
    out << "| " << rate.map << " | " << rate.counter << " | " << fixed(rate.thesis_per_second, 0) << " | "
        << fixed(rate.model_per_second, 0) << " | " << fixed(difference, 0) << " % | "
        << fixed(100 * rate.rms_residual, 0) << " % |\n";
  }
}

void write_cost_fit_summary(const CostFit& fit, std::ostream& out) {
  out << "\n## The thesis's machine, fitted\n\n"
      << "The thesis preset (`conditions = \"thesis\"`) charges a check and a look-up for the primitive work they "
         "do. Fitted to tables 4.1 to 4.5 on these runs: "
      << general(fit.seconds_per[0] * 1e6) << " us a grid cell walked, " << general(fit.seconds_per[1] * 1e6)
      << " us a rectangle tested, " << general(fit.seconds_per[2] * 1e6)
      << " us a point visited (thesis-cost-fit.md gives every row).\n\n";
  write_cost_fit_rates_markdown(fit, out);
}

void write_cost_fit_latex(const CostFit& fit, const std::filesystem::path& file) {
  std::ofstream tex(file, std::ios::binary | std::ios::trunc);
  tex << "\\begin{table}[htbp]\n\\centering\n"
      << "\\caption{The thesis's machine, fitted to its tables 4.1 to 4.5: " << general(fit.seconds_per[0] * 1e6)
      << "\\,$\\mu$s a grid cell walked, " << general(fit.seconds_per[1] * 1e6) << "\\,$\\mu$s a rectangle tested, "
      << general(fit.seconds_per[2] * 1e6)
      << "\\,$\\mu$s a point visited. Per map and counter, the thesis's rate beside the model's, and the root "
         "mean square of the relative residuals of the time.}\n"
      << "\\label{table:cost-fit}\n\\begin{tabular}{rlrrr}\n\\hline\n"
      << "map & counter & thesis per s & model per s & RMS residual \\\\\n\\hline\n";
  for (const CostFitRate& rate : cost_fit_rates(fit)) {
    tex << rate.map << " & " << rate.counter << " & " << fixed(rate.thesis_per_second, 0) << " & "
        << fixed(rate.model_per_second, 0) << " & " << fixed(100 * rate.rms_residual, 0) << "\\,\\% \\\\\n";
  }
  tex << "\\hline\n\\end{tabular}\n\\end{table}\n";
  if (!tex.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace replan::experiments
