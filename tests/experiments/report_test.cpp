#include "experiments/report/report.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"
#include "experiments/runner/experiment_runs_file.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using namespace replan::experiments;
using namespace replan::test_support;

namespace {

const fs::path small_runs = source("tests/data/experiments/runs-small.csv");

const PlannerSummary& cell(const Summary& summary, const std::string& scenario, const std::string& planner) {
  for (const PlannerSummary& row : summary.planners) {
    if (row.scenario == scenario && row.planner == planner) return row;
  }
  FAIL("no row for " << planner << " in " << scenario);
  throw std::logic_error("unreachable");
}

}  // namespace

// runs-small.csv holds, in dynamic-map1, six runs of multistage (run 3 fails; run 1
// touches an obstacle) and seven of drrt-adv (run 4 fails, run 2 touches, run 6 threw),
// and three failed runs of rrt-connect in "tiny". Expected values by hand; those marked
// python3 from an independent Python transcription (see statistics_test.cpp).
TEST_CASE("the summary's statistics of a small fixed runs.csv", "[report]") {
  const Summary summary = summarize(read_run_results(small_runs), std::nullopt);
  CHECK(summary.reference == "multistage");  // the default when it ran
  REQUIRE(summary.planners.size() == 3);
  CHECK(summary.planners[0].planner == "drrt-adv");  // sorted by scenario, then planner
  CHECK(summary.planners[2].scenario == "tiny");

  const PlannerSummary& multistage = cell(summary, "dynamic-map1", "multistage");
  CHECK(multistage.runs == 6);
  CHECK(multistage.errors == 0);
  CHECK(*multistage.success_rate() == Approx(100.0 * 5 / 6));
  CHECK(*multistage.success_without_contact_rate() == Approx(100.0 * 4 / 6));
  CHECK(*multistage.collision_checks_mean == Approx(140000.0 / 6));
  CHECK(*multistage.lookups_mean == Approx(6650.0 / 6));
  // Times 6.5, 7.25, 6, 8.5, 6.75: mean 7, squared deviations 3.625 over 4.
  CHECK(*multistage.time_mean == Approx(7));
  CHECK(*multistage.time_std == Approx(std::sqrt(3.625 / 4)));
  CHECK(*multistage.time_median == 6.75);
  CHECK(multistage.time_interval->low == Approx(6.35).epsilon(1e-12));  // python3
  CHECK(multistage.time_interval->high == Approx(7.8).epsilon(1e-12));  // python3
  CHECK_FALSE(multistage.reference_pairs);                              // the reference itself

  const PlannerSummary& drrt = cell(summary, "dynamic-map1", "drrt-adv");
  CHECK(drrt.runs == 6);
  CHECK(drrt.errors == 1);
  CHECK(*drrt.success_rate() == Approx(100.0 * 5 / 6));
  CHECK(*drrt.time_mean == Approx(8.7));
  CHECK(*drrt.time_median == 9.5);
  CHECK(drrt.time_interval->low == Approx(6.8).epsilon(1e-12));    // python3
  CHECK(drrt.time_interval->high == Approx(10.6).epsilon(1e-12));  // python3
  // Both reached the goal in runs 0, 1, 2 and 5: differences 3, 0, -1, 3. The zero is
  // dropped; ranks 1 for |-1| and 2.5 for each 3, so W+ = 5, mean 3, variance
  // 3 * 4 * 7 / 24 - (2^3 - 2) / 48 = 3.375.
  CHECK(*drrt.reference_pairs == 4);
  REQUIRE(drrt.versus_reference);
  CHECK(drrt.versus_reference->nonzero == 3);
  CHECK(drrt.versus_reference->w_plus == 5);
  CHECK(drrt.versus_reference->z == Approx(2 / std::sqrt(3.375)));
  // Exact: of the 8 sign patterns of ranks {1, 2.5, 2.5}, W+ takes 0, 1, 2.5, 2.5, 3.5,
  // 3.5, 5, 6; two reach 5, so p = 2 * 2 / 8.
  CHECK(drrt.versus_reference->p_two_sided == 0.5);

  const PlannerSummary& tiny = cell(summary, "tiny", "rrt-connect");
  CHECK(*tiny.success_rate() == 0);
  CHECK(*tiny.collision_checks_mean == 501);
  CHECK_FALSE(tiny.time_mean);
  CHECK_FALSE(tiny.time_interval);
  CHECK_FALSE(tiny.reference_pairs);  // the reference did not run there
}

TEST_CASE("the option --reference chooses the planner the others are tested against", "[report]") {
  const Summary summary = summarize(read_run_results(small_runs), std::string("drrt-adv"));
  const PlannerSummary& multistage = cell(summary, "dynamic-map1", "multistage");
  CHECK(*multistage.reference_pairs == 4);
  CHECK(multistage.versus_reference->z == Approx(-2 / std::sqrt(3.375)));
  CHECK_FALSE(cell(summary, "dynamic-map1", "drrt-adv").reference_pairs);
}

TEST_CASE("replan report writes summary.csv, summary.md and a LaTeX table per scenario", "[report]") {
  const fs::path folder = fs::temp_directory_path() / ("replan-report-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  fs::copy_file(small_runs, folder / "runs.csv");
  replan::experiments::ReportOptions options;
  options.folder = folder;
  options.thesis_reference = source("data/reference");
  replan::experiments::write_report(options);

  const std::string csv = contents(folder / "summary.csv");
  CHECK_THAT(csv, Catch::StartsWith("scenario,planner,runs,errors,success_rate,"));
  CHECK_THAT(csv, Catch::Contains("\ndynamic-map1,drrt-adv,6,1,83.33333333333333,"));
  CHECK_THAT(csv, Catch::Contains(",multistage,4,1.0886621079036347,0.5\n"));
  CHECK_THAT(csv, Catch::Contains("\ntiny,rrt-connect,3,0,0,501,41,,,,,,0,,,,\n"));

  const std::string markdown = contents(folder / "summary.md");
  CHECK_THAT(markdown, Catch::Contains("## dynamic-map1"));
  CHECK_THAT(markdown,
             Catch::Contains("| drrt-adv | 6 | 1 | 83.3 | 103333 | 5633 | 8.70 ± 2.67 | 9.50 | 6.80 – 10.60 |"));
  // Beside table 4.1: multistage's 7.00 s against the thesis's 6.62 s.
  CHECK_THAT(markdown, Catch::Contains("table 4.1 (dynamic environment, map 1)"));
  CHECK_THAT(markdown, Catch::Contains("| Multi-stage | multistage | 83.3 / 99 (0.84) | 23333 / 23502 (0.99) |"));
  CHECK_THAT(markdown, Catch::Contains("7.00 / 6.62 (1.06) |"));
  CHECK_THAT(markdown, Catch::Contains("| RRT-EP/N | rrt-epn (not run) | — / 100 |"));

  const std::string table = contents(folder / "tables/dynamic-map1.tex");
  CHECK_THAT(table, Catch::Contains("\\toprule") && Catch::Contains("\\bottomrule"));
  CHECK_THAT(table, Catch::Contains(
                        "multistage & 6 & 83.3 & 23333 & 1108 & 7.00 & 0.95 & 6.75 & [6.35, 7.80] & 66.7 & -- \\\\"));
  CHECK_THAT(table, Catch::Contains("drrt-adv & 6 & 83.3 &"));
  CHECK(fs::exists(folder / "tables/tiny.tex"));
  fs::remove_all(folder);
}

TEST_CASE("the thesis's numbers are found by scenario, our planners by its names", "[report]") {
  const replan::experiments::ThesisReference thesis(source("data/reference"));
  const auto unknown = thesis.for_scenario("unknown-map1");
  REQUIRE(unknown);
  CHECK(unknown->rows.size() == 6);
  CHECK(unknown->rows[1].planner == "rrt-epn");
  CHECK(*unknown->rows[1].collision_checks == 260688);
  CHECK(*unknown->rows[1].time_std == 2.08);
  const auto sweep = thesis.for_scenario("sweep-moving-map1-50");
  REQUIRE(sweep);
  CHECK(sweep->approximate);
  CHECK(sweep->rows.size() == 6);
  CHECK_FALSE(sweep->rows[0].collision_checks);
  CHECK_FALSE(thesis.for_scenario("static-map1"));
  CHECK_FALSE(thesis.for_scenario("sweep-moving-map1-35"));
  CHECK(replan::experiments::planner_for_thesis_name("MP-RRT-adv") == "mprrt-adv");
}
