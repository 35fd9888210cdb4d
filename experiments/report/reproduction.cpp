#include "experiments/report/reproduction.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>

#include "experiments/report/conditions_comparison.h"
#include "experiments/report/external_program.h"
#include "experiments/report/figures.h"
#include "experiments/report/paper.h"
#include "experiments/report/report.h"
#include "experiments/report/sensitivity_report.h"
#include "experiments/report/survivability_report.h"
#include "experiments/runner/experiment.h"
#include "experiments/runner/experiment_file.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

std::string elapsed_since(std::chrono::steady_clock::time_point start) {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return std::to_string(static_cast<long long>(seconds + 0.5)) + " s";
}

std::string runs_text(const ExperimentOutcome& outcome) {
  return std::to_string(outcome.planned) + " runs: " + std::to_string(outcome.skipped) + " from before, " +
         std::to_string(outcome.done) + " made now, of which " + std::to_string(outcome.failures) + " failed";
}

// The scenario files the experiments name, each once.
std::vector<fs::path> scenario_files(const std::vector<fs::path>& experiments) {
  std::vector<fs::path> files;
  for (const fs::path& experiment : experiments) {
    for (const Scenario& scenario : read_experiment_file(experiment).scenarios) {
      if (std::ranges::find(files, scenario.source) == files.end()) files.push_back(scenario.source);
    }
  }
  return files;
}

// The experiments of the chosen reproduction, before the sensitivity sweep.
std::vector<fs::path> main_files(const ReproduceOptions& options) {
  if (!options.experiments.empty()) return options.experiments;
  const fs::path& folder = options.experiment_folder;
  if (options.modern) return {folder / (options.quick ? "quick-modern.toml" : "modern.toml")};
  if (options.quick) return {folder / "quick.toml", folder / "quick-sweep.toml"};
  return {folder / "thesis-dynamic.toml", folder / "thesis-partial.toml", folder / "thesis-unknown.toml",
          folder / "thesis-sweep.toml"};
}

}  // namespace

std::vector<fs::path> reproduction_files(const ReproduceOptions& options) {
  std::vector<fs::path> files = main_files(options);
  if (options.sensitivity) {
    files.push_back(options.experiment_folder / (options.quick ? "quick-sensitivity.toml" : "sensitivity.toml"));
  }
  return files;
}

std::vector<fs::path> thesis_conditions_files(const ReproduceOptions& options) {
  if (!options.experiments.empty()) return options.thesis_conditions_experiments;
  if (options.today_only || options.modern) return {};
  const fs::path& folder = options.experiment_folder;
  std::vector<fs::path> files{folder / (options.quick ? "quick-thesis.toml" : "thesis.toml")};
  if (options.sensitivity) {
    files.push_back(folder / (options.quick ? "quick-thesis-sensitivity.toml" : "thesis-sensitivity.toml"));
  }
  return files;
}

fs::path reproduction_folder(const ReproduceOptions& options) {
  if (options.out) return *options.out;
  if (options.modern) return fs::path("results") / (options.quick ? "modern-quick" : "modern");
  return fs::path("results") / (options.quick ? "quick" : "full");
}

void reproduce(const ReproduceOptions& options, std::ostream& out, std::ostream& log, ProgressLine::Style style) {
  require_program("gnuplot", "gnuplot-nox");
  require_program("pdflatex", "texlive-latex-recommended");
  const fs::path folder = reproduction_folder(options);
  const auto start = std::chrono::steady_clock::now();

  ExperimentOptions experiment;
  experiment.files = reproduction_files(options);
  experiment.out = folder;
  experiment.jobs = options.jobs;
  experiment.guards = options.guards;
  const ExperimentOutcome outcome = run_experiment(experiment, log, style);
  std::optional<ExperimentOutcome> preset_outcome;
  ExperimentOptions preset = experiment;
  preset.files = thesis_conditions_files(options);
  preset.out = thesis_conditions_folder(folder);
  if (!preset.files.empty()) {
    log << "replan: the same under the thesis's conditions, into " << preset.out.string() << '\n';
    preset_outcome = run_experiment(preset, log, style);
  }
  log << "replan: experiments done in " << elapsed_since(start) << '\n';

  ReportOptions report;
  report.folder = folder;
  report.thesis_reference = options.thesis_reference;
  write_report(report);

  FigureOptions figures;
  figures.folder = folder;
  figures.plots = options.plots;
  figures.thesis_reference = options.thesis_reference;
  const FigureList drawn = write_figures(figures);
  if (options.modern) {
    SurvivabilityOptions survivability;
    survivability.scenario_files = scenario_files(experiment.files);
    survivability.out = folder;
    survivability.plots = options.plots;
    write_survivability(survivability, log);
  }

  if (options.sensitivity) {
    write_sensitivity({folder, options.thesis_reference, options.plots, ""});
    if (preset_outcome) {
      write_sensitivity(
          {thesis_conditions_folder(folder), options.thesis_reference, options.plots, "thesis-conditions/"});
    }
  }

  const fs::path pdf = build_paper({folder, options.paper});

  out << "runs        " << (folder / "runs.csv").string() << " (" << runs_text(outcome) << ")\n";
  if (preset_outcome) {
    out << "thesis's conditions " << (thesis_conditions_folder(folder) / "runs.csv").string() << " ("
        << runs_text(*preset_outcome) << "), each with its report and figures; both side by side in "
        << (folder / "conditions").string() << "/\n";
  }
  out << "manifest    " << (folder / "manifest.toml").string() << '\n'
      << "summary     " << (folder / "summary.md").string() << " and summary.csv\n"
      << "tables      " << (folder / "tables").string() << "/SCENARIO.tex, rankings in "
      << (folder / "rankings.tex").string() << '\n'
      << "figures     " << (folder / "figures").string() << "/: " << drawn.sweeps.size() << " sweep figures, "
      << drawn.box_plots.size() << " box plots (.svg and .pdf)\n"
      << (options.modern ? "survivability " + (folder / "survivability.md").string() + "\n" : std::string())
      << (options.sensitivity ? "sensitivity " + (folder / "sensitivity").string() + "/\n" : std::string())
      << "paper       " << pdf.string() << '\n'
      << "wall time   " << elapsed_since(start) << '\n';
}

}  // namespace replan::experiments
