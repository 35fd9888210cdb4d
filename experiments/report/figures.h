// `replan figures DIR`: the figures of an experiment's results, drawn by gnuplot from
// data files written beside them, each as SVG and PDF in DIR/figures/:
//   SWEEP-times, SWEEP-success   time to goal and success rate against the swept count
//                                (the thesis's figures 4.6 and 4.7), ours beside the thesis's
//   times-SCENARIO               a box plot of time to goal per planner
// The data files go to DIR/figures/data/, gnuplot's output to DIR/figures/gnuplot.log. When
// DIR/thesis-conditions holds runs (conditions_comparison.h), its figures are drawn too.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace replan::experiments {

struct FigureOptions {
  std::filesystem::path folder;
  std::filesystem::path plots;             // the gnuplot scripts (experiments/report/plots/)
  std::filesystem::path thesis_reference;  // data/reference/; its numbers are drawn when present
};

// The figures' file names without extension, relative to DIR/figures/.
struct FigureList {
  std::vector<std::string> sweeps;     // SWEEP-times and SWEEP-success
  std::vector<std::string> box_plots;  // times-SCENARIO
};

// Throws std::runtime_error when gnuplot is not installed (before anything is written),
// runs.csv does not read, or gnuplot fails (naming its log). The list is DIR's figures.
FigureList write_figures(const FigureOptions& options);

// The box plot's name of a scenario: "times-" and the scenario's LaTeX table name's stem.
std::string box_plot_name(const std::string& scenario);

}  // namespace replan::experiments
