#include "experiments/report/sensitivity_figures.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "experiments/report/figure_data.h"
#include "experiments/report/gnuplot_runner.h"
#include "experiments/report/report_latex.h"
#include "experiments/report/report_summary.h"
#include "geometry/base/number_text.h"

namespace replan::experiments {

namespace {

namespace fs = std::filesystem;

std::string value_or_nan(const std::optional<double>& value) { return value ? number_text(*value) : "NaN"; }

// The axis of a key the sweeps vary, in words; another key by its name.
std::string axis_label(const std::string& key) {
  static const std::vector<std::pair<std::string, std::string>> labels = {
      {"work_per_tick", "budget per tick [work units]"},
      {"robot_speed", "robot speed [units/s]"},
      {"moving.speed_scale", "obstacle speed [x the default 10-55 % of the robot's]"},
      {"sensor_range", "sensor range [units]"},
  };
  const auto found = std::ranges::find(labels, key, &std::pair<std::string, std::string>::first);
  return found == labels.end() ? key : found->second;
}

// A file name without dots or underscores, which LaTeX's graphics paths stumble on.
std::string figure_name(const std::string& key, const std::string& setting) {
  std::string name = key + "-" + setting;
  std::ranges::replace(name, '.', '-');
  std::ranges::replace(name, '_', '-');
  return name;
}

// Values spanning two orders of magnitude or more are drawn on a log axis.
bool spans_orders(const std::vector<SensitivityRow>& rows, const std::string& key) {
  double low = 0;
  double high = 0;
  bool first = true;
  for (const SensitivityRow& row : rows) {
    if (row.key != key) continue;
    low = first ? row.value : std::min(low, row.value);
    high = first ? row.value : std::max(high, row.value);
    first = false;
  }
  return low > 0 && high >= 100 * low;
}

// The planners of one figure, in the figures' order (figure_data.h), so each keeps its colour.
std::vector<std::string> panel_planners(const std::vector<SensitivityRow>& rows, const std::string& key,
                                        const std::string& setting) {
  Summary cells;
  for (const SensitivityRow& row : rows) {
    if (row.key != key || row.setting != setting) continue;
    PlannerSummary cell;
    cell.scenario = row.setting;
    cell.planner = row.planner;
    cells.planners.push_back(std::move(cell));
  }
  return figure_planner_order(cells, {setting});
}

}  // namespace

void write_sensitivity_data(const std::vector<SensitivityRow>& rows, const std::string& key, const std::string& setting,
                            const std::vector<std::string>& planners, const fs::path& file) {
  std::ofstream out(file, std::ios::binary);
  bool first = true;
  for (const std::string& planner : planners) {
    out << (first ? "" : "\n\n") << "value " << planner
        << " success_without_contact_rate time_mean time_low time_high\n";
    first = false;
    for (const SensitivityRow& row : rows) {
      if (row.key != key || row.setting != setting || row.planner != planner) continue;
      const auto& interval = row.time_interval;
      out << number_text(row.value) << ' ' << value_or_nan(row.success_rate) << ' '
          << value_or_nan(row.success_without_contact_rate) << ' ' << value_or_nan(row.time_mean) << ' '
          << (interval ? number_text(interval->low) : "NaN") << ' ' << (interval ? number_text(interval->high) : "NaN")
          << '\n';
    }
  }
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

std::vector<std::string> write_sensitivity_figures(const std::vector<SensitivityRow>& rows, const fs::path& plots,
                                                   const fs::path& figures, const SensitivityPaperPlace& place) {
  fs::create_directories(figures / "data");
  GnuplotRunner gnuplot(plots, figures);
  std::vector<std::pair<std::string, std::string>> panels;  // (key, setting), in the rows' order
  for (const SensitivityRow& row : rows) {
    if (std::ranges::find(panels, std::pair{row.key, row.setting}) == panels.end()) {
      panels.emplace_back(row.key, row.setting);
    }
  }
  std::vector<std::string> names;
  std::ofstream tex(figures / "figures.tex", std::ios::binary);
  tex << "% Written by `replan sensitivity`: one figure per swept key and setting.\n";
  for (const auto& [key, setting] : panels) {
    const std::vector<std::string> planners = panel_planners(rows, key, setting);
    const std::string name = figure_name(key, setting);
    const std::string data = "data/" + name + ".dat";
    write_sensitivity_data(rows, key, setting, planners, figures / data);
    gnuplot.draw("sensitivity.gp", {{"data", data},
                                    {"output", name},
                                    {"styles", planner_styles_text(planners)},
                                    {"xlabel", axis_label(key)},
                                    {"logx", spans_orders(rows, key) ? "1" : "0"},
                                    {"title", setting}});
    names.push_back(name);
    tex << "\\begin{figure}[htbp]\n  \\centering\n  \\resultgraphic{width=\\textwidth}{" << place.folder
        << "sensitivity/figures/" << name
        << ".pdf}\n  \\caption{S.R., success without contact and mean time to goal (95\\,\\% interval) in \\texttt{"
        << latex_escape(setting) << "} against \\texttt{" << latex_escape(key)
        << "}, every other key at its default.}\n  \\label{fig:sensitivity-" << name << place.label_suffix
        << "}\n\\end{figure}\n";
  }
  if (!tex.flush()) throw std::runtime_error((figures / "figures.tex").string() + ": cannot be written");
  gnuplot.write_log();
  return names;
}

}  // namespace replan::experiments
