// The `replan` command-line tool: one subcommand per job, each in its own file.
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "experiments/cli/bench_command.h"
#include "experiments/cli/collide_command.h"
#include "experiments/cli/list_planners_command.h"
#include "experiments/cli/run_command.h"
#include "experiments/cli/show_defaults_command.h"
#include "experiments/cli/verify_command.h"
#include "experiments/report/figures.h"
#include "experiments/report/ompl_export.h"
#include "experiments/report/paper.h"
#include "experiments/report/report.h"
#include "experiments/report/reproduction.h"
#include "experiments/runner/experiment.h"
#include "experiments/runner/merge.h"

namespace {

void add_collide(CLI::App& app, replan::experiments::CollideOptions& options, std::string& segments_file) {
  CLI::App* collide = app.add_subcommand("collide", "Answer collision queries against a map, one per line");
  collide->add_option("--map", options.map, "Map file: replan text map (.rmap), PBM or MovingAI .map")
      ->required()
      ->check(CLI::ExistingFile);
  collide
      ->add_option("--robot-half-size", options.robot_half_size,
                   "Half-size of the square robot (overrides the map's; PBM "
                   "and MovingAI default to 0)")
      ->check(CLI::NonNegativeNumber);
  collide->add_option("--pbm-scale", options.pbm_scale, "Map units per PBM pixel")->check(CLI::PositiveNumber);
  collide->add_option("--segments", segments_file, "Read queries from this file instead of standard input")
      ->check(CLI::ExistingFile);
  collide->callback([&options, &segments_file] {
    if (segments_file.empty()) {
      replan::experiments::run_collide(options, std::cin, "<stdin>", std::cout);
    } else {
      std::ifstream input(segments_file);
      replan::experiments::run_collide(options, input, segments_file, std::cout);
    }
  });
}

void add_run(CLI::App& app, replan::experiments::RunCommandOptions& options) {
  CLI::App* run = app.add_subcommand("run", "Run one planner once in a scenario; print its record as JSON");
  run->add_option("scenario", options.scenario, "Scenario file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--planner", options.planner, "Planner name (see list-planners)")->required();
  run->add_option("--run", options.run, "Run index: with the scenario's seed it fixes every random choice")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--variant", options.variant, "Which scenario of a sweep file, by name");
  run->add_option("--trace", options.trace, "Write every tick as CSV to this file");
  run->add_option("--svg", options.svg, "Draw the run as SVG to this file");
  run->callback([&options] { replan::experiments::run_run(options, std::cout); });
}

// In place on a terminal, a line now and then in a log file.
replan::experiments::ProgressLine::Style progress_style() {
  return isatty(STDERR_FILENO) ? replan::experiments::ProgressLine::Style::in_place
                               : replan::experiments::ProgressLine::Style::log_lines;
}

void add_run_guards(CLI::App& command, replan::experiments::RunGuards& guards) {
  command
      .add_option("--run-timeout", guards.timeout_seconds,
                  "Wall-clock seconds after which a run is killed and recorded as a timeout (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  command
      .add_option("--run-memory", guards.memory_mib,
                  "Address space of a run in MiB; beyond it the run is an out-of-memory error (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 30));
}

void add_experiment(CLI::App& app, replan::experiments::ExperimentOptions& options) {
  CLI::App* experiment =
      app.add_subcommand("experiment", "Run every (scenario, planner, run) of experiment files into DIR/runs.csv");
  experiment->add_option("files", options.files, "Experiment files (TOML)")->required()->check(CLI::ExistingFile);
  experiment->add_option("--out", options.out, "Output folder: runs.csv and manifest.toml")->required();
  experiment->add_option("--jobs", options.jobs, "Runs at a time (default: one per hardware thread)")
      ->check(CLI::PositiveNumber);
  add_run_guards(*experiment, options.guards);
  experiment->add_option("--shard", options.shard, "Run only part K of N of the runs (K/N, from 1/N to N/N)");
  experiment->add_flag_callback(
      "--no-resume", [&options] { options.resume = false; },
      "Discard the runs DIR holds and start afresh (by default they are kept and skipped)");
  experiment->callback([&options] { replan::experiments::run_experiment(options, std::cerr, progress_style()); });
}

void add_merge(CLI::App& app, std::filesystem::path& out, std::vector<std::filesystem::path>& folders) {
  CLI::App* merge = app.add_subcommand("merge", "Join the output folders of an experiment's shards into one");
  merge->add_option("out", out, "The merged folder (must hold no runs.csv yet)")->required();
  merge->add_option("folders", folders, "The shard folders")->required()->check(CLI::ExistingDirectory);
  merge->callback([&out, &folders] {
    const auto merged = replan::experiments::merge_folders(out, folders);
    std::cerr << "replan: " << merged.rows << " runs merged into " << (out / "runs.csv").string() << '\n';
  });
}

void add_report(CLI::App& app, replan::experiments::ReportOptions& options) {
  CLI::App* report = app.add_subcommand(
      "report", "Summarise DIR/runs.csv: summary.csv, summary.md, tables/SCENARIO.tex and rankings.tex");
  report->add_option("folder", options.folder, "An experiment's output folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  report->add_option("--reference", options.reference,
                     "Planner the others are tested against (default: multistage if it ran, else the first by name)");
  options.thesis_reference = REPLAN_REFERENCE_DIR;
  report
      ->add_option("--thesis-reference", options.thesis_reference,
                   "Folder of the thesis's published numbers (thesis.csv, thesis-sweep.csv)")
      ->capture_default_str();
  report->callback([&options] { replan::experiments::write_report(options); });
}

void add_figures(CLI::App& app, replan::experiments::FigureOptions& options) {
  CLI::App* figures = app.add_subcommand(
      "figures", "Draw DIR/figures/: time and success rate against a sweep's count, box plots of time (gnuplot)");
  figures->add_option("folder", options.folder, "An experiment's output folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  options.plots = REPLAN_PLOTS_DIR;
  options.thesis_reference = REPLAN_REFERENCE_DIR;
  figures->add_option("--thesis-reference", options.thesis_reference, "Folder of the thesis's published numbers")
      ->capture_default_str();
  figures->callback([&options] {
    const auto list = replan::experiments::write_figures(options);
    std::cerr << "replan: " << list.sweeps.size() + list.box_plots.size() << " figures written to "
              << (options.folder / "figures").string() << '\n';
  });
}

void add_paper(CLI::App& app, replan::experiments::PaperOptions& options) {
  CLI::App* paper =
      app.add_subcommand("paper", "Set the paper around a report folder's tables and figures: DIR/paper.pdf");
  paper->add_option("folder", options.folder, "A folder `replan report` and `replan figures` have written")
      ->required()
      ->check(CLI::ExistingDirectory);
  options.source = REPLAN_PAPER_DIR;
  paper->callback([&options] { std::cout << replan::experiments::build_paper(options).string() << '\n'; });
}

void add_reproduce(CLI::App& app, replan::experiments::ReproduceOptions& options) {
  CLI::App* reproduce = app.add_subcommand(
      "reproduce", "Regenerate the thesis's results chapter: experiments, report, figures and paper");
  reproduce->add_flag("--quick", options.quick, "10 runs per planner and setting instead of the thesis's 100");
  reproduce->add_option("--out", options.out, "Output folder (default: results/quick or results/full)");
  reproduce->add_option("--jobs", options.jobs, "Runs at a time (default: one per hardware thread)")
      ->check(CLI::PositiveNumber);
  reproduce->add_option("--experiments", options.experiments, "Run these experiment files instead of the thesis's")
      ->check(CLI::ExistingFile);
  add_run_guards(*reproduce, options.guards);
  options.experiment_folder = REPLAN_EXPERIMENTS_DIR;
  options.thesis_reference = REPLAN_REFERENCE_DIR;
  options.plots = REPLAN_PLOTS_DIR;
  options.paper = REPLAN_PAPER_DIR;
  reproduce->callback([&options] { replan::experiments::reproduce(options, std::cout, std::cerr, progress_style()); });
}

void add_verify(CLI::App& app, replan::experiments::VerifyOptions& options) {
  CLI::App* verify = app.add_subcommand(
      "verify", "Re-check a path exactly: every segment in collision, the obstacle and the penetration depth");
  verify->add_option("--map", options.map, "Map file: replan text map (.rmap), PBM or MovingAI .map")
      ->required()
      ->check(CLI::ExistingFile);
  verify->add_option("--path", options.path, "The path: one 'x y' waypoint a line, '#' starts a comment")
      ->required()
      ->check(CLI::ExistingFile);
  verify
      ->add_option("--robot-half-size", options.robot_half_size, "Half-size of the square robot (overrides the map's)")
      ->check(CLI::NonNegativeNumber);
  verify->add_option("--pbm-scale", options.pbm_scale, "Map units per PBM pixel")->check(CLI::PositiveNumber);
  verify->callback([&options] {
    if (replan::experiments::run_verify(options, std::cout) > 0) throw CLI::RuntimeError(1);
  });
}

void add_bench(CLI::App& app, replan::experiments::BenchOptions& options) {
  CLI::App* bench = app.add_subcommand(
      "bench", "The speed race: time to first solution, median over seeds, with exact re-checks and C.C., N.N.");
  bench->add_option("problems", options.problems, "Static scenario files (.toml) or MovingAI scenario files (.scen)")
      ->required()
      ->check(CLI::ExistingFile);
  bench->add_option("--planner", options.planners, "NAME or NAME,key=value,... (repeat; the first is the reference)")
      ->capture_default_str();
  bench->add_option("--seeds", options.seeds, "Runs per problem and planner")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench->add_option("--timeout", options.timeout_seconds, "Seconds a run may take before it counts as unsolved")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench->add_option("--runs", options.runs, "Write one CSV row per run to this file");
  bench->callback([&options] { replan::experiments::run_bench(options, std::cout); });
}

void add_export_ompl(CLI::App& app, std::filesystem::path& folder, std::filesystem::path& out) {
  CLI::App* export_ompl = app.add_subcommand(
      "export-ompl", "Write DIR/runs.csv as OMPL benchmark logs, one a scenario, for ompl_benchmark_statistics");
  export_ompl->add_option("folder", folder, "An experiment's output folder")->required()->check(CLI::ExistingDirectory);
  export_ompl->add_option("--out", out, "Folder for the logs (default: DIR/ompl)");
  export_ompl->callback([&folder, &out] {
    for (const auto& log : replan::experiments::export_ompl_logs(folder, out)) std::cout << log.string() << '\n';
  });
}

void add_listings(CLI::App& app) {
  app.add_subcommand("list-planners", "Print the registered planner names, one a line")->callback([] {
    replan::experiments::list_planners(std::cout);
  });
  app.add_subcommand("show-defaults", "Print every scenario key with its default and meaning")->callback([] {
    replan::experiments::show_defaults(std::cout);
  });
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  CLI::App app{
      "replan: on-line path planning among moving, appearing and "
      "unknown obstacles"};
  app.require_subcommand(1);
  replan::experiments::CollideOptions collide_options;
  std::string segments_file;
  add_collide(app, collide_options, segments_file);
  replan::experiments::RunCommandOptions run_options;
  add_run(app, run_options);
  replan::experiments::ExperimentOptions experiment_options;
  add_experiment(app, experiment_options);
  std::filesystem::path merge_out;
  std::vector<std::filesystem::path> merge_folders;
  add_merge(app, merge_out, merge_folders);
  replan::experiments::ReportOptions report_options;
  add_report(app, report_options);
  replan::experiments::FigureOptions figure_options;
  add_figures(app, figure_options);
  replan::experiments::PaperOptions paper_options;
  add_paper(app, paper_options);
  replan::experiments::ReproduceOptions reproduce_options;
  add_reproduce(app, reproduce_options);
  replan::experiments::VerifyOptions verify_options;
  add_verify(app, verify_options);
  replan::experiments::BenchOptions bench_options;
  add_bench(app, bench_options);
  std::filesystem::path export_folder, export_out;
  add_export_ompl(app, export_folder, export_out);
  add_listings(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const std::exception& error) {
    std::cerr << "replan: error: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
