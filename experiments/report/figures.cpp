#include "experiments/report/figures.h"

#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

#include "experiments/report/conditions_comparison.h"
#include "experiments/report/external_program.h"
#include "experiments/report/figure_data.h"
#include "experiments/report/gnuplot_runner.h"
#include "experiments/report/report_latex.h"
#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"
#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::string box_plot_name(const std::string& scenario) {
  return "times-" + fs::path(latex_table_name(scenario)).stem().string();
}

FigureList write_figures(const FigureOptions& options) {
  require_program("gnuplot", "gnuplot-nox");
  const std::vector<RunResult> results = read_run_results(options.folder / "runs.csv");
  const Summary summary = summarize(results, std::nullopt);
  std::optional<ThesisReference> thesis;
  if (!options.thesis_reference.empty() && fs::exists(options.thesis_reference / "thesis.csv")) {
    thesis.emplace(options.thesis_reference);
  }
  const ThesisReference* reference = thesis ? &*thesis : nullptr;

  const fs::path figures = options.folder / "figures";
  fs::create_directories(figures / "data");
  GnuplotRunner gnuplot(options.plots, figures);
  FigureList list;
  for (const SweepFamily& sweep : sweep_families(summary, read_manifest(options.folder))) {
    std::vector<std::string> scenarios;
    for (const auto& member : sweep.members) scenarios.push_back(member.second);
    const std::vector<std::string> planners = figure_planner_order(summary, scenarios);
    const std::string stem = fs::path(latex_table_name(sweep.name)).stem().string();
    const std::string data = "data/" + stem + ".dat";
    write_sweep_data(summary, sweep, reference, planners, figures / data);
    for (const std::string measure : {"times", "success"}) {
      const std::string name = stem + "-" + measure;
      gnuplot.draw(
          "sweep-" + measure + ".gp",
          {{"data", data}, {"output", name}, {"styles", planner_styles_text(planners)}, {"xlabel", sweep.axis_label}});
      list.sweeps.push_back(name);
    }
  }
  std::string scenario;
  for (const PlannerSummary& planner : summary.planners) {
    if (planner.scenario == scenario) continue;
    scenario = planner.scenario;
    const std::vector<std::string> planners = figure_planner_order(summary, {scenario});
    const std::string name = box_plot_name(scenario);
    const std::string times = "data/" + name + ".dat";
    const std::string means = "data/" + name + "-means.dat";
    write_time_data(results, summary, scenario, reference, planners, figures / times, figures / means);
    std::size_t arrivals = 0;
    for (const PlannerSummary& row : summary.planners) {
      if (row.scenario == scenario) arrivals += row.successes;
    }
    gnuplot.draw("time-boxplot.gp", {{"times", times},
                                     {"means", means},
                                     {"output", name},
                                     {"styles", planner_styles_text(planners)},
                                     {"title", "time to goal in " + scenario},
                                     {"arrivals", std::to_string(arrivals)}});
    list.box_plots.push_back(name);
  }
  gnuplot.write_log();
  if (has_thesis_conditions(options.folder)) {
    FigureOptions preset = options;
    preset.folder = thesis_conditions_folder(options.folder);
    write_figures(preset);
  }
  return list;
}

}  // namespace replan::experiments
