// Both presets side by side, on hand-made runs of dynamic-map1 (the thesis's table 4.1),
// ten runs each of multistage and drrt-adv:
//   today:               multistage 10 + i s, drrt-adv twice that; multistage touches an
//                        obstacle in run 0 only
//   thesis's conditions: multistage 10 + i s, drrt-adv half that
// multistage checks 100 times per run, drrt-adv 1000, under both. So "multistage is
// faster" holds today and fails under the thesis's conditions, "fewer checks" holds under
// both, and multistage's time is 14.5 ± 3.03 s under both (mean of 10..19, sample
// deviation sqrt(55 / 6)).
#include "experiments/report/conditions_comparison.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "experiments/report/claims_reader.h"
#include "experiments/report/conditions_claims.h"
#include "experiments/report/report.h"
#include "experiments/runner/experiment_runs_file.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using namespace replan::experiments;
using replan::test_support::contents;
using replan::test_support::fresh_folder;
using replan::test_support::source;

namespace {

void write_runs(const fs::path& file, double drrt_factor, bool contact_in_run_0) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << "scenario,planner,run,seed,success,success_without_contact,time_to_goal,collision_checks,lookups,"
         "path_length,planning_cpu_seconds,stalled_seconds,restarts,contacts,first_contact_time,min_clearance,ticks,"
         "peak_rss_mib,status\n";
  for (int run = 0; run < 10; ++run) {
    const double time = 10 + run;
    const bool touched = contact_in_run_0 && run == 0;
    out << "dynamic-map1,multistage," << run << ",1,true," << (touched ? "false" : "true") << ',' << time
        << ",100,10,900,0.5,0,0," << (touched ? "1,1" : "0,") << ",1.5,100,,ok\n";
    out << "dynamic-map1,drrt-adv," << run << ",1,true,true," << drrt_factor * time
        << ",1000,10,900,0.5,0,0,0,,1.5,100,,ok\n";
  }
}

// data/reference/'s thesis numbers with the claims of tests/data/conditions/claims.toml.
fs::path reference_folder(const fs::path& folder) {
  const fs::path reference = folder / "reference";
  fs::create_directories(reference);
  for (const char* file : {"thesis.csv", "thesis-sweep.csv"}) {
    fs::copy_file(source("data/reference") / file, reference / file);
  }
  fs::copy_file(source("tests/data/conditions/claims.toml"), reference / "claims.toml");
  return reference;
}

fs::path both_presets(const std::string& name) {
  const fs::path folder = fresh_folder(name);
  write_runs(folder / "runs.csv", 2, true);
  write_runs(thesis_conditions_folder(folder) / "runs.csv", 0.5, false);
  return folder;
}

}  // namespace

TEST_CASE("each claim's verdict under both presets, and which change", "[conditions-comparison]") {
  const fs::path folder = both_presets("conditions-claims");
  CHECK(has_thesis_conditions(folder));
  CHECK_FALSE(has_thesis_conditions(thesis_conditions_folder(folder)));
  write_conditions_comparison(folder, reference_folder(folder));

  const std::string claims = contents(folder / "conditions/claims.csv");
  CHECK_THAT(claims, Catch::Contains("multistage-faster,1,HOLDS,every setting,FAILS,,yes\n"));
  CHECK_THAT(claims, Catch::Contains("multistage-fewer-cc,2,HOLDS,every setting,HOLDS,every setting,no\n"));
  const std::string latex = contents(folder / "conditions/claims.tex");
  CHECK_THAT(latex, Catch::Contains("today: 2 HOLDS, 0 PARTLY, 0 FAILS"));
  CHECK_THAT(latex, Catch::Contains("the thesis's conditions: 1 HOLDS, 0 PARTLY, 1 FAILS"));
  CHECK_THAT(latex, Catch::Contains("\\textbf{FAILS}"));  // the verdict that changes
  const std::string summary = contents(folder / "summary.md");
  CHECK_THAT(summary, Catch::Contains("1 change their verdict"));
  fs::remove_all(folder);
}

TEST_CASE("the thesis's table beside both presets' numbers, planners in the thesis's order",
          "[conditions-comparison]") {
  const fs::path folder = both_presets("conditions-tables");
  write_conditions_comparison(folder, reference_folder(folder));
  const std::string table = contents(folder / "conditions/dynamic-map1.tex");
  CHECK_THAT(table, Catch::Contains("\\label{table:conditions-dynamic-map1}"));
  CHECK_THAT(table, Catch::Contains("table 4.1"));
  // The thesis's table 4.1 row of the multi-stage planner, then ours: 9 of 10 runs untouched today.
  CHECK_THAT(table, Catch::Contains("multistage & thesis & 99 & -- & 23502 & 1122 & 6.62 & 0.70 \\\\\n"
                                    " & today & 100 & 90 & 100 & 10 & 14.50 & 3.03 \\\\\n"
                                    " & thesis's conditions & 100 & 100 & 100 & 10 & 14.50 & 3.03 \\\\\n"));
  // drrt-adv: twice multistage's times today (29 ± 6.06), half under the thesis's conditions.
  CHECK_THAT(table, Catch::Contains(" & today & 100 & 100 & 1000 & 10 & 29.00 & 6.06 \\\\\n"));
  CHECK_THAT(table, Catch::Contains(" & thesis's conditions & 100 & 100 & 1000 & 10 & 7.25 & 1.51 \\\\\n"));
  // The thesis lists the multi-stage planner first, DRRT-adv after it.
  CHECK(table.find("multistage & thesis") < table.find("drrt-adv & thesis"));
  fs::remove_all(folder);
}

TEST_CASE("replan report of a folder with both presets reports each and both side by side", "[conditions-comparison]") {
  const fs::path folder = both_presets("conditions-report");
  ReportOptions options;
  options.folder = folder;
  options.thesis_reference = reference_folder(folder);
  write_report(options);
  for (const char* file :
       {"summary.md", "claims.csv", "thesis-conditions/summary.md", "thesis-conditions/claims.csv",
        "thesis-conditions/tables/dynamic-map1.tex", "conditions/claims.csv", "conditions/dynamic-map1.tex"}) {
    CHECK(fs::exists(folder / file));
  }
  // Each folder's claims are decided on its own runs.
  CHECK_THAT(contents(folder / "claims.csv"), Catch::Contains("multistage-faster,1,HOLDS"));
  CHECK_THAT(contents(folder / "thesis-conditions/claims.csv"), Catch::Contains("multistage-faster,1,FAILS"));
  CHECK_THAT(contents(folder / "summary.md"), Catch::Contains("## Under today's conditions and the thesis's"));
  CHECK_THAT(contents(folder / "COLUMNS.md"), Catch::Contains("conditions/claims.csv"));
  fs::remove_all(folder);
}

TEST_CASE("verdicts of different claims are refused side by side", "[conditions-comparison]") {
  const fs::path folder = fresh_folder("conditions-mismatch");
  write_runs(folder / "runs.csv", 2, false);
  const std::vector<RunResult> runs = read_run_results(folder / "runs.csv");
  std::vector<Claim> claims = read_claims(source("tests/data/conditions/claims.toml"));
  const std::vector<ClaimResult> both = evaluate_claims(claims, runs);
  claims.pop_back();
  const ConditionsVerdicts verdicts{both, evaluate_claims(claims, runs)};
  CHECK_THROWS_AS(write_conditions_claims_csv(verdicts, folder / "claims.csv"), std::invalid_argument);
  fs::remove_all(folder);
}
