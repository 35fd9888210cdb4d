// The `replan` command-line tool: one subcommand per job, each in its own file.
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>

#include "experiments/cli/bench_command.h"
#include "experiments/cli/collide_command.h"
#include "experiments/cli/conform_command.h"
#include "experiments/cli/data_paths.h"
#include "experiments/cli/describe_command.h"
#include "experiments/cli/huge_page_heap.h"
#include "experiments/cli/list_planners_command.h"
#include "experiments/cli/run_command.h"
#include "experiments/cli/show_defaults_command.h"
#include "experiments/cli/verify_command.h"
#include "experiments/report/figures.h"
#include "experiments/report/ompl_export.h"
#include "experiments/report/paper.h"
#include "experiments/report/report.h"
#include "experiments/report/reproduction.h"
#include "experiments/report/sensitivity_report.h"
#include "experiments/report/survivability_report.h"
#include "experiments/runner/experiment.h"
#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/merge.h"
#include "experiments/runner/runs_comparison.h"
#include "geometry/base/number_text.h"
#include "geometry/base/parse_decimal.h"
#include "planners/catalogue/plugin_loader.h"

namespace {

// The exit codes, a contract with scripts (README.md, "Exit codes").
constexpr int exit_success = 0;
constexpr int exit_negative_finding = 1;  // collide or verify found a collision, compare a difference
constexpr int exit_bad_input = 2;         // bad usage, a bad or unreadable input, an unwritable output

// Lengths above this are refused: a map scaled beyond it has no finite extent to speak of.
constexpr double max_length = 1e12;

// CLI11's Range and PositiveNumber let NaN through (every comparison with it is false) and
// print their bounds with 309 digits; this one refuses NaN and infinities in plain words.
CLI::Validator finite_range(double min, double max, bool min_included = true) {
  const std::string bounds =
      std::string(min_included ? "[" : "(") + replan::number_text(min) + ", " + replan::number_text(max) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const replan::ParsedDecimal parsed = replan::parse_finite_decimal(text);
        if (!parsed.value) return parsed.problem;
        const double value = *parsed.value;
        if (value > max || value < min || (!min_included && value == min)) {
          return "'" + text + "' is outside " + bounds;
        }
        return {};
      },
      "FINITE in " + bounds);
}

// Jobs and seeds beyond this are a typing error, not a plan.
constexpr long long max_count = 1'000'000;

// A whole number in [min, max], named plainly (CLI11's PositiveNumber prints DBL_MAX in full).
CLI::Validator whole_range(long long min, long long max) {
  const std::string bounds = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        long long value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error != std::errc() || end != text.data() + text.size()) return "'" + text + "' is not a whole number";
        if (value < min || value > max) return "'" + text + "' is outside " + bounds;
        return {};
      },
      "WHOLE in " + bounds);
}

void add_collide(CLI::App& app, replan::experiments::CollideOptions& options, std::string& segments_file,
                 bool& negative_finding) {
  CLI::App* collide = app.add_subcommand("collide", "Answer collision queries against a map, one per line");
  collide->add_option("--map", options.map, "Map file: replan text map (.rmap), PBM or MovingAI .map")
      ->required()
      ->check(CLI::ExistingFile);
  collide
      ->add_option("--robot-half-size", options.robot_half_size,
                   "Half-size of the square robot (overrides the map's; PBM "
                   "and MovingAI default to 0)")
      ->check(finite_range(0, max_length));
  collide->add_option("--pbm-scale", options.pbm_scale, "Map units per PBM pixel")
      ->check(finite_range(0, max_length, false));
  collide->add_option("--segments", segments_file, "Read queries from this file instead of standard input")
      ->check(CLI::ExistingFile);
  collide->callback([&options, &segments_file, &negative_finding] {
    std::size_t blocked = 0;
    if (segments_file.empty()) {
      blocked = replan::experiments::run_collide(options, std::cin, "<stdin>", std::cout);
    } else {
      std::ifstream input(segments_file);
      if (!input) throw std::runtime_error(segments_file + ": cannot be opened");
      blocked = replan::experiments::run_collide(options, input, segments_file, std::cout);
    }
    negative_finding = blocked > 0;
  });
}

void add_run(CLI::App& app, replan::experiments::RunCommandOptions& options) {
  CLI::App* run = app.add_subcommand("run", "Run one planner once in a scenario; print its record as JSON");
  run->add_option("scenario", options.scenario, "Scenario file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--planner", options.planner, "Planner name (see list-planners)")->required();
  run->add_option("--run", options.run, "Run index: with the scenario's seed it fixes every random choice")
      ->check(whole_range(0, std::numeric_limits<int>::max()));
  run->add_option("--variant", options.variant, "Which scenario of a sweep file, by name");
  run->add_option("--trace", options.trace, "Write every tick as CSV to this file");
  run->add_option("--svg", options.svg, "Draw the run as SVG to this file");
  run->add_option("--html", options.html,
                  "Write a replay of the run to this file: one self-contained HTML page to open in a browser "
                  "(play, pause, step, scrub; #tick=N in its address shows tick N)");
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
      ->check(finite_range(0, 1e6));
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
      ->check(whole_range(1, max_count));
  add_run_guards(*experiment, options.guards);
  experiment->add_option("--shard", options.shard, "Run only part K of N of the runs (K/N, from 1/N to N/N)");
  experiment->add_flag_callback(
      "--no-resume", [&options] { options.resume = false; },
      "Discard the runs DIR holds and start afresh (by default they are kept and skipped)");
  experiment->add_flag("--extend", options.extend,
                       "Add the runs of experiments DIR was not written by (by default refused)");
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
  options.thesis_reference = replan::experiments::data_paths().reference();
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
  const auto data = replan::experiments::data_paths();
  options.plots = data.plots();
  options.thesis_reference = data.reference();
  figures->add_option("--thesis-reference", options.thesis_reference, "Folder of the thesis's published numbers")
      ->capture_default_str();
  figures->callback([&options] {
    const auto list = replan::experiments::write_figures(options);
    std::cerr << "replan: " << list.sweeps.size() + list.box_plots.size() << " figures written to "
              << (options.folder / "figures").string() << '\n';
  });
}

void add_sensitivity(CLI::App& app, replan::experiments::SensitivityOptions& options) {
  CLI::App* sensitivity = app.add_subcommand(
      "sensitivity", "Where each claim's verdict changes along a sensitivity sweep: DIR/sensitivity/ (gnuplot)");
  sensitivity->add_option("folder", options.folder, "An output folder of data/experiments/sensitivity.toml's runs")
      ->required()
      ->check(CLI::ExistingDirectory);
  const auto data = replan::experiments::data_paths();
  options.plots = data.plots();
  options.thesis_reference = data.reference();
  sensitivity->add_option("--thesis-reference", options.thesis_reference, "Folder of claims.toml")
      ->capture_default_str();
  sensitivity->callback([&options] {
    const auto outcome = replan::experiments::write_sensitivity(options);
    std::cerr << "replan: " << outcome.sweeps << " sweeps, " << outcome.flips.size() << " changes of verdict, in "
              << (options.folder / "sensitivity").string() << '\n';
  });
}

void add_paper(CLI::App& app, replan::experiments::PaperOptions& options) {
  CLI::App* paper =
      app.add_subcommand("paper", "Set the paper around a report folder's tables and figures: DIR/paper.pdf");
  paper->add_option("folder", options.folder, "A folder `replan report` and `replan figures` have written")
      ->required()
      ->check(CLI::ExistingDirectory);
  options.source = replan::experiments::data_paths().paper();
  paper->callback([&options] { std::cout << replan::experiments::build_paper(options).string() << '\n'; });
}

void add_reproduce(CLI::App& app, replan::experiments::ReproduceOptions& options) {
  CLI::App* reproduce = app.add_subcommand(
      "reproduce", "Regenerate the thesis's results chapter: experiments, report, figures and paper");
  reproduce->add_flag("--quick", options.quick, "10 runs per planner and setting instead of the thesis's 100");
  reproduce->add_flag("--modern", options.modern,
                      "Today's planners beside the thesis's six (data/experiments/modern.toml), with each dynamic "
                      "setting's survivability");
  reproduce->add_flag("--sensitivity", options.sensitivity,
                      "Also the sensitivity sweep (data/experiments/sensitivity.toml, or quick-sensitivity.toml with "
                      "--quick) and where each claim's verdict changes along it (DIR/sensitivity/)");
  reproduce->add_flag("--today-only", options.today_only,
                      "Only today's conditions: not also the thesis's (data/experiments/thesis.toml or "
                      "quick-thesis.toml into DIR/thesis-conditions)");
  reproduce->add_option("--out", options.out,
                        "Output folder (default: results/quick or results/full; with --modern, results/modern-quick "
                        "or results/modern)");
  reproduce->add_option("--jobs", options.jobs, "Runs at a time (default: one per hardware thread)")
      ->check(whole_range(1, max_count));
  CLI::Option* experiments =
      reproduce->add_option("--experiments", options.experiments, "Run these experiment files instead of the thesis's")
          ->check(CLI::ExistingFile);
  reproduce
      ->add_option("--thesis-conditions-experiments", options.thesis_conditions_experiments,
                   "With --experiments: run these too, into DIR/thesis-conditions, and put both side by side")
      ->check(CLI::ExistingFile)
      ->needs(experiments);
  add_run_guards(*reproduce, options.guards);
  const auto data = replan::experiments::data_paths();
  options.experiment_folder = data.experiments();
  options.thesis_reference = data.reference();
  options.plots = data.plots();
  options.paper = data.paper();
  reproduce->callback([&options] { replan::experiments::reproduce(options, std::cout, std::cerr, progress_style()); });
}

void add_verify(CLI::App& app, replan::experiments::VerifyOptions& options,
                replan::experiments::VerifyExecutionOptions& execution, bool& negative_finding) {
  CLI::App* verify = app.add_subcommand(
      "verify",
      "Re-check a path exactly (--map, --path): every segment in collision, the obstacle and the penetration depth; "
      "or an executed run (--scenario, --run, --trace): every contact with its time, obstacle and depth");
  CLI::Option* map = verify->add_option("--map", options.map, "Map file: replan text map (.rmap), PBM or MovingAI .map")
                         ->check(CLI::ExistingFile);
  CLI::Option* path =
      verify->add_option("--path", options.path, "The path: one 'x y' waypoint a line, '#' starts a comment")
          ->check(CLI::ExistingFile);
  verify
      ->add_option("--robot-half-size", options.robot_half_size, "Half-size of the square robot (overrides the map's)")
      ->check(finite_range(0, max_length));
  verify->add_option("--pbm-scale", options.pbm_scale, "Map units per PBM pixel")
      ->check(finite_range(0, max_length, false));
  CLI::Option* scenario = verify->add_option("--scenario", execution.scenario, "Scenario file (.toml) of the run")
                              ->check(CLI::ExistingFile);
  CLI::Option* run = verify->add_option("--run", execution.run, "Index of the run")->check(whole_range(0, max_count));
  CLI::Option* trace =
      verify->add_option("--trace", execution.trace, "The run's trace (replan run --trace)")->check(CLI::ExistingFile);
  for (CLI::Option* of_path : {map, path}) {
    for (CLI::Option* of_run : {scenario, run, trace}) of_path->excludes(of_run);
  }
  // Which of the two checks runs is decided by its options; each needs all of its own.
  const auto require = [](std::initializer_list<CLI::Option*> options) {
    for (CLI::Option* option : options) {
      if (!*option) throw CLI::RequiredError(option->get_name());
    }
  };
  verify->callback([=, &options, &execution, &negative_finding] {
    if (*scenario || *run || *trace) {
      require({scenario, run, trace});
      negative_finding = replan::experiments::run_verify_execution(execution, std::cout) > 0;
    } else {
      require({map, path});
      negative_finding = replan::experiments::run_verify(options, std::cout) > 0;
    }
  });
}

struct CompareOptions {
  std::filesystem::path before, after;
  std::size_t rows_shown = 10;
};

void add_compare(CLI::App& app, CompareOptions& options, bool& negative_finding) {
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Whether two runs.csv hold the same runs, value for value, CPU seconds and peak memory aside (exit 1 if not)");
  compare->add_option("before", options.before, "The first runs.csv")->required()->check(CLI::ExistingFile);
  compare->add_option("after", options.after, "The second runs.csv")->required()->check(CLI::ExistingFile);
  compare->add_option("--show", options.rows_shown, "How many differing runs to list")
      ->check(whole_range(0, max_count));
  compare->callback([&options, &negative_finding] {
    const auto comparison = replan::experiments::compare_runs(replan::experiments::read_runs_file(options.before),
                                                              replan::experiments::read_runs_file(options.after));
    replan::experiments::write_runs_comparison(comparison, options.rows_shown, std::cout);
    negative_finding = !comparison.identical();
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
      ->check(whole_range(1, max_count));
  // Far below where std::chrono's nanosecond clock overflows (about 9.2e9 s).
  bench->add_option("--timeout", options.timeout_seconds, "Seconds a run may take before it counts as unsolved")
      ->capture_default_str()
      ->check(finite_range(0, 1e6, false));
  bench->add_option("--runs", options.runs, "Write one CSV row per run to this file");
  bench->callback([&options] { replan::experiments::run_bench(options, std::cout); });
}

void add_conform(CLI::App& app, replan::experiments::ConformOptions& options, bool& check_failed) {
  CLI::App* conform = app.add_subcommand(
      "conform", "Check a planner: defaults, certified static paths, determinism, work per tick, closed-loop runs");
  conform->add_option("planner", options.planner, "Planner name (see list-planners)")->required();
  // The bundled scenario files sit beside the bundled experiment files.
  options.scenarios = replan::experiments::data_paths().scenarios();
  conform->callback(
      [&options, &check_failed] { check_failed = !replan::experiments::run_conform(options, std::cout); });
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

void add_describe(CLI::App& app, std::string& planner) {
  CLI::App* describe =
      app.add_subcommand("describe", "Print a planner's summary and every parameter with default, range and reason");
  describe->add_option("planner", planner, "Planner name (see list-planners)")->required();
  describe->callback([&planner] { replan::experiments::run_describe(planner, std::cout); });
}

void add_survivability(CLI::App& app, replan::experiments::SurvivabilityOptions& options) {
  CLI::App* survivability = app.add_subcommand(
      "survivability", "How long a robot standing still at random free places survives the moving obstacles");
  survivability->add_option("scenarios", options.scenario_files, "Scenario files (TOML; sweeps give each count)")
      ->required()
      ->check(CLI::ExistingFile);
  survivability->add_option("--out", options.out, "Output folder: survivability.csv, .md and figures/")->required();
  survivability->add_option("--runs", options.survival.runs, "Run indices, each with its own obstacle motion")
      ->capture_default_str()
      ->check(whole_range(1, 100000));
  survivability->add_option("--places", options.survival.places, "Random free places per run")
      ->capture_default_str()
      ->check(whole_range(1, 100000));
  survivability->add_option("--horizon", options.survival.horizon_seconds, "Simulated seconds to watch each place")
      ->capture_default_str()
      ->check(finite_range(0, 1e5, false));
  options.plots = replan::experiments::data_paths().plots();
  survivability->callback([&options] { replan::experiments::write_survivability(options, std::cout); });
}

// Global, before or after the subcommand: the plugins load while the command line is read,
// before any command runs.
void add_plugins(CLI::App& app, std::vector<std::filesystem::path>& files) {
  app.fallthrough();
  app.add_option("--plugin", files, "Load a planner plugin (a shared library, see planners/catalogue/plugin.h)")
      ->allow_extra_args(false)  // one file an occurrence: the next word may be the command
      ->check(CLI::ExistingFile)
      ->each([](const std::string& file) { replan::planners::load_plugin(file); });
}

void add_listings(CLI::App& app) {
  app.add_subcommand("list-planners", "Print the registered planner names, one a line")->callback([] {
    replan::experiments::list_planners(std::cout);
  });
  app.add_subcommand("show-defaults", "Print every scenario key with its default and meaning")->callback([] {
    replan::experiments::show_defaults(std::cout);
  });
}

// CLI11 answers an unknown subcommand with "A subcommand is required" or a list of
// unexpected arguments; this names it.
std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  const std::string name = argv[1];
  for (const CLI::App* subcommand : app.get_subcommands({})) {
    if (subcommand->get_name() == name) return std::nullopt;
  }
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  replan::experiments::restart_with_huge_page_heap(argv);
  std::ios::sync_with_stdio(false);
  CLI::App app{
      "replan: on-line path planning among moving, appearing and "
      "unknown obstacles"};
  app.require_subcommand(1);
  std::vector<std::filesystem::path> plugin_files;
  add_plugins(app, plugin_files);  // first: its fallthrough is inherited by the subcommands added after
  app.set_version_flag("--version", "replan " + replan::experiments::program_version());
  bool negative_finding = false;  // a collision found, or a conformance check failed
  replan::experiments::CollideOptions collide_options;
  std::string segments_file;
  add_collide(app, collide_options, segments_file, negative_finding);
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
  replan::experiments::SensitivityOptions sensitivity_options;
  add_sensitivity(app, sensitivity_options);
  replan::experiments::PaperOptions paper_options;
  add_paper(app, paper_options);
  replan::experiments::ReproduceOptions reproduce_options;
  add_reproduce(app, reproduce_options);
  replan::experiments::VerifyOptions verify_options;
  replan::experiments::VerifyExecutionOptions verify_execution_options;
  add_verify(app, verify_options, verify_execution_options, negative_finding);
  CompareOptions compare_options;
  add_compare(app, compare_options, negative_finding);
  replan::experiments::BenchOptions bench_options;
  add_bench(app, bench_options);
  replan::experiments::ConformOptions conform_options;
  add_conform(app, conform_options, negative_finding);
  std::filesystem::path export_folder, export_out;
  add_export_ompl(app, export_folder, export_out);
  std::string described_planner;
  add_describe(app, described_planner);
  replan::experiments::SurvivabilityOptions survivability_options;
  add_survivability(app, survivability_options);
  add_listings(app);
  if (const auto name = unknown_subcommand(app, argc, argv)) {
    std::cerr << "replan: error: no command named '" << *name << "' (replan --help lists the commands)\n";
    return exit_bad_input;
  }
  try {
    if (const char* plugin_path = std::getenv("REPLAN_PLUGIN_PATH"))
      replan::planners::load_plugins_on_path(plugin_path);
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version are successes; every other parse error is bad usage.
    return app.exit(error) == 0 ? exit_success : exit_bad_input;
  } catch (const std::exception& error) {
    std::cerr << "replan: error: " << error.what() << '\n';
    return exit_bad_input;
  }
  return negative_finding ? exit_negative_finding : exit_success;
}
