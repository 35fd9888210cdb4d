#include "experiments/report/reproduction.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "experiments/report/external_program.h"
#include "experiments/runner/experiment_file.h"
#include "experiments/runner/experiment_runs_file.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using replan::experiments::ReproduceOptions;
using replan::test_support::source;

namespace {

ReproduceOptions bundled_options() {
  ReproduceOptions options;
  options.experiment_folder = source("data/experiments");
  options.thesis_reference = source("data/reference");
  options.plots = source("experiments/report/plots");
  options.paper = source("paper");
  return options;
}

std::size_t total_runs(const std::vector<fs::path>& files) {
  std::size_t runs = 0;
  for (const fs::path& file : files) {
    const auto experiment = replan::experiments::read_experiment_file(file);
    for (const auto& scenario : experiment.scenarios) {
      runs += static_cast<std::size_t>(scenario.runs) * experiment.planners.size();
    }
  }
  return runs;
}

}  // namespace

TEST_CASE("the quick and the full reproduction run the bundled experiment files", "[reproduce]") {
  ReproduceOptions options = bundled_options();
  options.quick = true;
  const auto quick = replan::experiments::reproduction_files(options);
  CHECK(replan::experiments::reproduction_folder(options) == fs::path("results/quick"));
  // Five settings and five sweep counts, six planners, ten runs each.
  CHECK(total_runs(quick) == 10 * 6 * 10);
  // The same settings and sweep under the thesis's conditions, into thesis-conditions/.
  const auto quick_thesis = replan::experiments::thesis_conditions_files(options);
  REQUIRE(quick_thesis.size() == 1);
  CHECK(total_runs(quick_thesis) == 10 * 6 * 10);
  CHECK(replan::experiments::read_experiment_file(quick_thesis[0]).scenarios[0].conditions ==
        replan::experiments::Conditions::thesis);
  options.quick = false;
  const auto full = replan::experiments::reproduction_files(options);
  CHECK(replan::experiments::reproduction_folder(options) == fs::path("results/full"));
  CHECK(full.size() == 4);
  CHECK(total_runs(full) == 10 * 6 * 100);  // as the thesis: 100 runs per planner
  CHECK(total_runs(replan::experiments::thesis_conditions_files(options)) == 10 * 6 * 100);
  options.today_only = true;
  CHECK(replan::experiments::thesis_conditions_files(options).empty());
  options.today_only = false;
  options.modern = true;  // today's planners run under today's conditions only
  CHECK(replan::experiments::thesis_conditions_files(options).empty());
  options.modern = false;
  options.out = "elsewhere";
  CHECK(replan::experiments::reproduction_folder(options) == fs::path("elsewhere"));
}

TEST_CASE("reproduce --sensitivity adds the sensitivity sweep's experiment file, quick or full", "[reproduce]") {
  ReproduceOptions options = bundled_options();
  options.sensitivity = true;
  options.quick = true;
  const auto quick = replan::experiments::reproduction_files(options);
  REQUIRE(quick.size() == 3);
  CHECK(quick.back().filename() == "quick-sensitivity.toml");
  // And under the thesis's conditions, its budget in microseconds: four values at 30 and 50
  // obstacles, six planners, 2 runs.
  const auto quick_thesis = replan::experiments::thesis_conditions_files(options);
  REQUIRE(quick_thesis.size() == 2);
  CHECK(quick_thesis.back().filename() == "quick-thesis-sensitivity.toml");
  CHECK(total_runs({quick_thesis.back()}) == 2 * 4 * 6 * 2);
  // Budget 4 values, robot and obstacle speed 3 each, at 30 and 50 obstacles; sensor range 3
  // values in two settings: 26 scenarios, six planners, 2 runs.
  CHECK(total_runs({quick.back()}) == 26 * 6 * 2);
  options.quick = false;
  const auto full = replan::experiments::reproduction_files(options);
  REQUIRE(full.size() == 5);
  // Budget 8 values, robot and obstacle speed 5 each, at 30 and 50; sensor range 5 in two.
  CHECK(total_runs({full.back()}) == 46 * 6 * 50);
  CHECK(total_runs({replan::experiments::thesis_conditions_files(options).back()}) == 2 * 8 * 6 * 20);
}

// The whole pipeline on the runner's tiny experiment: twelve runs of a few milliseconds.
TEST_CASE("replan reproduce runs the experiments, then the report, figures and paper", "[reproduce]") {
  if (!replan::experiments::find_program("gnuplot") || !replan::experiments::find_program("pdflatex")) {
    WARN("gnuplot or pdflatex is not installed: reproduce is not run");
    return;
  }
  const fs::path folder = fs::temp_directory_path() / ("replan-reproduce-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  ReproduceOptions options = bundled_options();
  options.experiments = {source("tests/data/experiments/tiny.toml")};
  options.thesis_conditions_experiments = {source("tests/data/experiments/tiny-thesis.toml")};
  options.out = folder;
  options.jobs = 2;
  std::ostringstream out;
  std::ostringstream log;
  replan::experiments::reproduce(options, out, log, replan::experiments::ProgressLine::Style::log_lines);

  CHECK(replan::experiments::read_runs_file(folder / "runs.csv").size() == 12);
  CHECK_THAT(out.str(), Catch::Contains("(12 runs: 0 from before, 12 made now, of which 0 failed)"));
  CHECK(replan::experiments::read_runs_file(folder / "thesis-conditions/runs.csv").size() == 2);
  CHECK_THAT(out.str(), Catch::Contains("(2 runs: 0 from before, 2 made now, of which 0 failed)"));
  CHECK_THAT(out.str(), Catch::Contains((folder / "paper.pdf").string()));
  for (const char* file :
       {"manifest.toml", "summary.md", "summary.csv", "rankings.tex", "tables/tiny-corridor.tex",
        "figures/times-tiny-corridor.svg", "figures/times-tiny-walled-goal.pdf", "figures/tiny-speeds-times.svg",
        "figures/tiny-speeds-success.pdf", "paper.pdf", "thesis-conditions/summary.md",
        "thesis-conditions/figures/times-tiny-corridor.pdf", "conditions/tiny-corridor.tex"}) {
    CHECK(fs::exists(folder / file));
  }
  // The sweep's axis names the key the manifest shows varying.
  std::ifstream sweep(folder / "figures/data/tiny-speeds.dat");
  std::string heading;
  std::getline(sweep, heading);
  CHECK_THAT(heading, Catch::Contains("(robot_speed)"));

  // A second reproduction resumes: every run is already there.
  std::ostringstream again;
  replan::experiments::reproduce(options, again, log, replan::experiments::ProgressLine::Style::log_lines);
  CHECK_THAT(again.str(), Catch::Contains("(12 runs: 12 from before, 0 made now"));
  CHECK_THAT(again.str(), Catch::Contains("(2 runs: 2 from before, 0 made now"));
  fs::remove_all(folder);
}
