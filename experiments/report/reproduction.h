// `replan reproduce [--quick]`: thesis chapter 4 regenerated from scratch in one command.
// It runs the experiments (resuming what the output folder holds) under today's conditions
// and under the thesis's, then writes the report, the figures and the paper, and says where
// each is:
//   quick  data/experiments/quick.toml and quick-sweep.toml: every setting and the sweep,
//          10 runs per planner (default folder results/quick); under the thesis's
//          conditions quick-thesis.toml, into its thesis-conditions/ (conditions_comparison.h)
//   full   data/experiments/thesis-*.toml: 100 runs per planner, as the thesis
//          (default folder results/full); under the thesis's conditions thesis.toml
// and with `modern` today's planners beside the thesis's (quick-modern.toml or modern.toml,
// folder results/modern-quick or results/modern), with the survivability of every scenario
// that has moving obstacles (survivability_report.h); with `sensitivity` also
// quick-sensitivity.toml or sensitivity.toml into the same folder, and its flips
// (sensitivity_report.h), and (quick-)thesis-sensitivity.toml into thesis-conditions/.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <vector>

#include "experiments/runner/experiment_progress.h"
#include "experiments/runner/experiment_runner.h"

namespace replan::experiments {

struct ReproduceOptions {
  bool quick = false;
  bool modern = false;
  bool sensitivity = false;                  // also (quick-)sensitivity.toml and `replan sensitivity`'s results
  bool today_only = false;                   // not also under the thesis's conditions (never with `modern`)
  std::optional<std::filesystem::path> out;  // default: results/quick or results/full
  std::size_t jobs = 0;                      // 0: one per hardware thread
  // Other experiment files instead of the thesis's (a researcher's own, or a test's).
  std::vector<std::filesystem::path> experiments;
  // With `experiments`: these run under the thesis's conditions (none when empty).
  std::vector<std::filesystem::path> thesis_conditions_experiments;
  RunGuards guards;
  // Where the bundled pieces live: data/experiments/, data/reference/, experiments/report/plots/, paper/.
  std::filesystem::path experiment_folder;
  std::filesystem::path thesis_reference;
  std::filesystem::path plots;
  std::filesystem::path paper;
};

// The experiment files a reproduction runs into its folder, and into its thesis-conditions/.
std::vector<std::filesystem::path> reproduction_files(const ReproduceOptions& options);
std::vector<std::filesystem::path> thesis_conditions_files(const ReproduceOptions& options);
std::filesystem::path reproduction_folder(const ReproduceOptions& options);

// Checks that gnuplot and pdflatex are installed before any run starts; throws as
// run_experiment, write_report, write_figures and build_paper do. Progress goes to `log`,
// the places of the results to `out`.
void reproduce(const ReproduceOptions& options, std::ostream& out, std::ostream& log, ProgressLine::Style style);

}  // namespace replan::experiments
