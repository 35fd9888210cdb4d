#include "experiments/report/figures.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "experiments/report/external_program.h"
#include "experiments/report/figure_data.h"
#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"
#include "experiments/runner/experiment_runs_file.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using replan::experiments::Summary;
using namespace replan::test_support;

namespace {

const fs::path fixture = source("tests/data/experiments/runs-rankings.csv");

}  // namespace

// runs-rankings.csv: dynamic-map1 (multistage, rrt-epn, drrt-adv, mprrt-adv, rrt) and the
// sweep sweep-moving-map1-10 and -20 (multistage, drrt-adv); the made-up reference of
// tests/data/reference-small has multistage at both counts and drrt-adv at 10 only.
TEST_CASE("sweeps are told by their scenarios' names, their axis by the manifest", "[figures]") {
  const Summary summary = replan::experiments::summarize(replan::experiments::read_run_results(fixture), std::nullopt);
  auto sweeps = replan::experiments::sweep_families(summary, std::nullopt);
  REQUIRE(sweeps.size() == 1);  // dynamic-map1 ends in "map1", not in "-<number>"
  CHECK(sweeps[0].name == "sweep-moving-map1");
  CHECK(sweeps[0].members ==
        std::vector<std::pair<int, std::string>>{{10, "sweep-moving-map1-10"}, {20, "sweep-moving-map1-20"}});
  CHECK(sweeps[0].axis_label == "swept value");

  replan::experiments::Manifest manifest;
  for (const int count : {10, 20}) {
    const std::string name = "sweep-moving-map1-" + std::to_string(count);
    manifest.scenarios[name].keys = {{"name", name}, {"moving.count", std::to_string(count)}, {"seed", "1"}};
  }
  sweeps = replan::experiments::sweep_families(summary, manifest);
  CHECK(sweeps[0].axis_label == "number of moving obstacles");
}

TEST_CASE("planners keep the thesis's legend order and their colours", "[figures]") {
  const Summary summary = replan::experiments::summarize(replan::experiments::read_run_results(fixture), std::nullopt);
  const auto order = replan::experiments::figure_planner_order(summary, {"dynamic-map1"});
  CHECK(order == std::vector<std::string>{"multistage", "drrt-adv", "mprrt-adv", "rrt-epn", "rrt"});
  // style.gp: 1 multistage, 2 drrt-noadv, 3 drrt-adv, 4 mprrt-noadv, 5 mprrt-adv, 6 rrt-epn.
  CHECK(replan::experiments::planner_style("drrt-adv", order) == 3);
  CHECK(replan::experiments::planner_style("rrt-epn", order) == 6);
  CHECK(replan::experiments::planner_style("rrt", order) == 7);
}

TEST_CASE("the figures' data files", "[figures]") {
  const auto rows = replan::experiments::read_run_results(fixture);
  const Summary summary = replan::experiments::summarize(rows, std::nullopt);
  const replan::experiments::ThesisReference thesis(source("tests/data/reference-small"));
  const fs::path folder = fresh_folder("figure-data");

  const auto sweeps = replan::experiments::sweep_families(summary, std::nullopt);
  replan::experiments::write_sweep_data(summary, sweeps.at(0), &thesis, {"multistage", "drrt-adv"},
                                        folder / "sweep.dat");
  // Columns: count, our mean time, its interval, our success rate, the thesis's time and
  // rate. Multistage: times 5 and 7 at 10 (every resample's mean is 5, 6 or 7, a quarter
  // of them 5 and a quarter 7, so the 95 % interval is [5, 7]), one run of 8 of two at 20.
  // drrt-adv: 10 in one run of two at 10, no success at 20, no reference value there.
  const std::string sweep = contents(folder / "sweep.dat");
  CHECK_THAT(sweep, Catch::Contains("count \"multistage\" time_ci_low time_ci_high success_rate thesis_time "
                                    "thesis_success_rate\n10 6 5 7 100 5.7 100\n20 8 8 8 50 6.4 100\n\n\n"
                                    "count \"drrt-adv\""));
  CHECK_THAT(sweep, Catch::EndsWith("\n10 10 10 10 50 9.2 100\n20 NaN NaN NaN 0 NaN NaN\n"));

  replan::experiments::write_time_data(rows, summary, "dynamic-map1", &thesis,
                                       {"multistage", "drrt-adv", "mprrt-adv", "rrt-epn", "rrt"}, folder / "times.dat",
                                       folder / "means.dat");
  CHECK_THAT(
      contents(folder / "times.dat"),
      Catch::EndsWith("# multistage\n9\n11\n\n\n# drrt-adv\n30\n\n\n# mprrt-adv\n14\n16\n\n\n# rrt-epn\n6\n8\n\n\n"
                      "# rrt\nNaN\n"));
  CHECK_THAT(contents(folder / "means.dat"),
             Catch::EndsWith("\n1 \"multistage\" 10 6\n2 \"drrt-adv\" 30 20\n3 \"mprrt-adv\" 15 15\n"
                             "4 \"rrt-epn\" 7 8\n5 \"rrt\" NaN NaN\n"));
  fs::remove_all(folder);
}

TEST_CASE("replan figures draws every figure with gnuplot, as SVG and PDF", "[figures]") {
  if (!replan::experiments::find_program("gnuplot")) {
    WARN("gnuplot is not installed: the figures are not drawn");
    return;
  }
  const fs::path folder = fresh_folder("figures");
  fs::copy_file(fixture, folder / "runs.csv");
  replan::experiments::FigureOptions options;
  options.folder = folder;
  options.plots = source("experiments/report/plots");
  options.thesis_reference = source("tests/data/reference-small");
  const replan::experiments::FigureList list = replan::experiments::write_figures(options);
  CHECK(list.sweeps == std::vector<std::string>{"sweep-moving-map1-times", "sweep-moving-map1-success"});
  CHECK(list.box_plots ==
        std::vector<std::string>{"times-dynamic-map1", "times-sweep-moving-map1-10", "times-sweep-moving-map1-20"});
  for (const auto* names : {&list.sweeps, &list.box_plots}) {
    for (const std::string& name : *names) {
      const std::string svg = contents(folder / "figures" / (name + ".svg"));
      CHECK_THAT(svg, Catch::Contains("<svg") && Catch::Contains("multistage"));
      CHECK_THAT(contents(folder / "figures" / (name + ".pdf")), Catch::StartsWith("%PDF"));
    }
  }
  // The legend names every planner of the box plot, including the one that never arrived.
  CHECK_THAT(contents(folder / "figures/times-dynamic-map1.svg"),
             Catch::Contains("rrt-epn") && Catch::Contains(">rrt<"));
  fs::remove_all(folder);
}

TEST_CASE("replan figures needs gnuplot and says so", "[figures]") {
  const fs::path folder = fresh_folder("figures-no-gnuplot");
  fs::copy_file(fixture, folder / "runs.csv");
  const char* path = std::getenv("PATH");
  const std::string saved = path ? path : "";
  ::setenv("PATH", folder.c_str(), 1);
  replan::experiments::FigureOptions options;
  options.folder = folder;
  options.plots = source("experiments/report/plots");
  CHECK_THROWS_WITH(replan::experiments::write_figures(options),
                    Catch::Contains("gnuplot is not on PATH") && Catch::Contains("gnuplot-nox"));
  ::setenv("PATH", saved.c_str(), 1);
  CHECK_FALSE(fs::exists(folder / "figures"));
  fs::remove_all(folder);
}
