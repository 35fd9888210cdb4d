// The sensitivity report on hand-made runs of a tiny sweep of work_per_tick over 5, 10, 20
// and 100 (given in the order 10, 5, 100, 20, so that a sort by text would put them
// wrong), in dynamic-map1 (30 obstacles) and sweep-moving-map1-50, runs 0..3 each:
//   slow takes 10 + i s; its run 0 touches an obstacle (success without contact 3 of 4);
//   fast takes 0.5 x slow's time; varying 2 x slow's at 5 and 100, 0.5 x at 10 and 20;
//   fragile takes 20 + i s, but fails every run of sweep-moving-map1-50 at 20 and 100.
// Paired runs with a = k x b have a ratio of means of exactly k in every resample, so the
// verdicts follow by hand:
//   fast-faster (fast < slow, dynamic-map1 and dynamic-map2): holds everywhere, never flips,
//     and is cut to dynamic-map1;
//   varying-faster (varying < slow, both swept settings): FAILS, HOLDS, HOLDS, FAILS, two flips;
//   fragile-drop (fragile's S.R. at 50 below its S.R. at 30, sweep-moving-map1-30 being
//     dynamic-map1's runs): 1 / 1 = [1, 1] is no drop at 5 and 10, 0 / 1 a drop at 20 and 100;
//   partial-only (partially-known-map1): about no swept setting, so left out.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "experiments/report/claims_reader.h"
#include "experiments/report/external_program.h"
#include "experiments/report/paper.h"
#include "experiments/report/report.h"
#include "experiments/report/sensitivity_flips.h"
#include "experiments/report/sensitivity_report.h"
#include "experiments/report/sensitivity_runs.h"
#include "experiments/report/sensitivity_table.h"
#include "experiments/runner/experiment_runs_file.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using namespace replan::experiments;
using replan::test_support::contents;
using replan::test_support::fresh_folder;
using replan::test_support::source;
using Verdict = ClaimResult::Verdict;

namespace {

constexpr const char* claims_text = R"([[claim]]
id = "fast-faster"
section = "1"
words = "fast is faster"
metric = "time"
kind = "less"
a = "fast"
b = "slow"
settings = ["dynamic-map1", "dynamic-map2"]

[[claim]]
id = "varying-faster"
section = "2"
words = "varying is faster"
metric = "time"
kind = "less"
a = "varying"
b = "slow"
settings = ["dynamic-map1", "sweep-moving-map1-50"]

[[claim]]
id = "fragile-drop"
section = "3"
words = "fragile loses success at 50"
metric = "success_rate"
kind = "drop"
a = "fragile"
baseline = "sweep-moving-map1-30"
settings = ["sweep-moving-map1-40", "sweep-moving-map1-50"]

[[claim]]
id = "partial-only"
section = "4"
words = "fast is faster where obstacles hide"
metric = "time"
kind = "less"
a = "fast"
b = "slow"
settings = ["partially-known-map1"]
)";

RunResult run(const std::string& scenario, const std::string& planner, int index, std::optional<double> time,
              bool touched = false) {
  RunResult result;
  result.record.scenario = scenario;
  result.record.planner = planner;
  result.record.run = index;
  result.record.seed = 1;
  result.record.success = time.has_value();
  result.record.success_without_contact = time.has_value() && !touched;
  result.record.time_to_goal = time;
  result.record.contacts = touched ? 1 : 0;
  result.record.ticks = 100;
  return result;
}

std::vector<RunResult> sweep_runs() {
  std::vector<RunResult> runs;
  for (const std::string value : {"10", "5", "100", "20"}) {
    const bool varying_slower = value == "5" || value == "100";
    for (const std::string setting : {"dynamic-map1", "sweep-moving-map1-50"}) {
      const std::string scenario = setting + "@work_per_tick-" + value;
      const bool fragile_fails = setting == "sweep-moving-map1-50" && (value == "20" || value == "100");
      for (int i = 0; i < 4; ++i) {
        const double slow = 10 + i;
        runs.push_back(run(scenario, "slow", i, slow, i == 0));
        runs.push_back(run(scenario, "fast", i, 0.5 * slow));
        runs.push_back(run(scenario, "varying", i, (varying_slower ? 2 : 0.5) * slow));
        runs.push_back(run(scenario, "fragile", i, fragile_fails ? std::nullopt : std::optional<double>(20 + i)));
      }
    }
  }
  runs.push_back(run("dynamic-map1", "slow", 0, 10));  // not a sensitivity run: left out
  return runs;
}

std::vector<Claim> test_claims(const fs::path& folder) {
  std::ofstream(folder / "claims.toml", std::ios::binary) << claims_text;
  return read_claims(folder / "claims.toml");
}

const ClaimAlongSweep& along(const std::vector<ClaimAlongSweep>& claims, const std::string& id) {
  for (const ClaimAlongSweep& claim : claims) {
    if (claim.claim.id == id) return claim;
  }
  FAIL("no claim " << id);
  throw std::logic_error("unreachable");
}

const SensitivityRow& row(const std::vector<SensitivityRow>& rows, const std::string& value, const std::string& setting,
                          const std::string& planner) {
  for (const SensitivityRow& candidate : rows) {
    if (candidate.value_text == value && candidate.setting == setting && candidate.planner == planner) {
      return candidate;
    }
  }
  FAIL("no row " << value << " " << setting << " " << planner);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("a sensitivity run's name gives its setting, key and value", "[sensitivity]") {
  const auto point = sensitivity_point("sweep-moving-map1-50@moving.speed_scale-0.25");
  REQUIRE(point);
  CHECK(point->setting == "sweep-moving-map1-50");
  CHECK(point->key == "moving.speed_scale");
  CHECK(point->value_text == "0.25");
  CHECK(point->value == 0.25);
  CHECK_FALSE(sensitivity_point("dynamic-map1"));
  CHECK_THROWS_WITH(sensitivity_point("dynamic-map1@speed-1"),
                    Catch::Matchers::Contains("'speed' is not a scenario key"));
  CHECK_THROWS_WITH(sensitivity_point("dynamic-map1@robot_speed-fast"), Catch::Matchers::Contains("fast"));
  CHECK_THROWS_WITH(sensitivity_point("dynamic-map1@robot_speed"), Catch::Matchers::Contains("no '-'"));
  CHECK_THROWS_WITH(sensitivity_point("@robot_speed-1"), Catch::Matchers::Contains("no setting"));
}

TEST_CASE("a sweep's values come in numeric order, each with its runs renamed to their setting", "[sensitivity]") {
  const std::vector<SensitivitySweep> sweeps = sensitivity_sweeps(sweep_runs());
  REQUIRE(sweeps.size() == 1);
  CHECK(sweeps[0].key == "work_per_tick");
  CHECK(sweeps[0].settings == std::vector<std::string>{"dynamic-map1", "sweep-moving-map1-50"});
  REQUIRE(sweeps[0].values.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(sweeps[0].values[i].text == std::vector<std::string>{"5", "10", "20", "100"}[i]);
    CHECK(sweeps[0].values[i].runs.size() == 2 * 4 * 4);
  }
  CHECK(sweeps[0].values[0].runs[0].record.scenario == "dynamic-map1");
}

TEST_CASE("sensitivity.csv's aggregates are the runs' S.R., success without contact and mean time", "[sensitivity]") {
  const std::vector<SensitivityRow> rows = sensitivity_rows(sensitivity_sweeps(sweep_runs()));
  // 4 values x 2 settings x 4 planners.
  CHECK(rows.size() == 32);
  const SensitivityRow& slow = row(rows, "5", "dynamic-map1", "slow");
  CHECK(slow.key == "work_per_tick");
  CHECK(slow.runs == 4);
  CHECK(*slow.success_rate == 100);
  CHECK(*slow.success_without_contact_rate == 75);
  CHECK(*slow.time_mean == Approx(11.5));  // (10 + 11 + 12 + 13) / 4
  // A resampled mean of four of 10..13 lies in [10, 13], around 11.5.
  CHECK(slow.time_interval->low >= 10);
  CHECK(slow.time_interval->low < 11.5);
  CHECK(slow.time_interval->high > 11.5);
  CHECK(slow.time_interval->high <= 13);
  CHECK(*row(rows, "100", "dynamic-map1", "varying").time_mean == Approx(23));  // 2 x 11.5
  const SensitivityRow& fragile = row(rows, "20", "sweep-moving-map1-50", "fragile");
  CHECK(*fragile.success_rate == 0);
  CHECK(*fragile.success_without_contact_rate == 0);
  CHECK_FALSE(fragile.time_mean);
  CHECK(*row(rows, "10", "sweep-moving-map1-50", "fragile").time_mean == Approx(21.5));
}

TEST_CASE("each claim's verdict at each value, and the values between which it changes", "[sensitivity]") {
  const fs::path folder = fresh_folder("sensitivity-claims");
  const std::vector<SensitivitySweep> sweeps = sensitivity_sweeps(sweep_runs());
  const std::vector<ClaimAlongSweep> claims = claims_along_sweep(test_claims(folder), sweeps[0]);
  REQUIRE(claims.size() == 3);  // partial-only is about no swept setting

  const ClaimAlongSweep& never = along(claims, "fast-faster");
  CHECK(never.claim.settings == std::vector<std::string>{"dynamic-map1"});
  CHECK(never.verdicts == std::vector<Verdict>(4, Verdict::holds));
  CHECK(verdict_flips(never).empty());

  const ClaimAlongSweep& twice = along(claims, "varying-faster");
  CHECK(twice.verdicts == std::vector<Verdict>{Verdict::fails, Verdict::holds, Verdict::holds, Verdict::fails});
  const std::vector<VerdictFlip> flips = verdict_flips(twice);
  REQUIRE(flips.size() == 2);
  CHECK(flips[0].below == "5");
  CHECK(flips[0].above == "10");
  CHECK(flips[0].from == Verdict::fails);
  CHECK(flips[0].to == Verdict::holds);
  CHECK(flips[1].below == "20");
  CHECK(flips[1].above == "100");
  CHECK(flips[1].from == Verdict::holds);
  CHECK(flips[1].to == Verdict::fails);

  const ClaimAlongSweep& drop = along(claims, "fragile-drop");
  CHECK(drop.claim.settings == std::vector<std::string>{"sweep-moving-map1-50"});
  CHECK(drop.verdicts == std::vector<Verdict>{Verdict::fails, Verdict::fails, Verdict::holds, Verdict::holds});
  REQUIRE(verdict_flips(drop).size() == 1);
  CHECK(verdict_flips(drop)[0].below == "10");
  CHECK(verdict_flips(drop)[0].above == "20");
  fs::remove_all(folder);
}

TEST_CASE("a value without data is passed over: the flip is between the values either side", "[sensitivity]") {
  ClaimAlongSweep claim;
  claim.claim.id = "c";
  claim.key = "robot_speed";
  claim.value_texts = {"50", "100", "150", "200"};
  claim.verdicts = {Verdict::holds, Verdict::no_data, Verdict::holds, Verdict::partly};
  const std::vector<VerdictFlip> flips = verdict_flips(claim);
  REQUIRE(flips.size() == 1);
  CHECK(flips[0].below == "150");
  CHECK(flips[0].above == "200");
  claim.verdicts = {Verdict::holds, Verdict::no_data, Verdict::fails, Verdict::fails};
  REQUIRE(verdict_flips(claim).size() == 1);
  CHECK(verdict_flips(claim)[0].below == "50");
  CHECK(verdict_flips(claim)[0].above == "150");
}

TEST_CASE("a drop keeps its baseline or is left out", "[sensitivity]") {
  Claim drop;
  drop.kind = ClaimKind::drop;
  drop.baseline = "sweep-moving-map1-30";
  drop.settings = {"sweep-moving-map1-40", "sweep-moving-map1-50"};
  CHECK_FALSE(claim_on_settings(drop, {"sweep-moving-map1-50"}));
  const auto cut = claim_on_settings(drop, settings_with_aliases({"dynamic-map1", "sweep-moving-map1-50"}));
  REQUIRE(cut);
  CHECK(cut->settings == std::vector<std::string>{"sweep-moving-map1-50"});
}

TEST_CASE("replan sensitivity writes its tables, flips, markdown and figures", "[sensitivity]") {
  if (!find_program("gnuplot")) {
    WARN("gnuplot is not installed: replan sensitivity is not run");
    return;
  }
  const fs::path folder = fresh_folder("sensitivity-report");
  std::vector<RunRow> rows;
  for (const RunResult& result : sweep_runs()) rows.push_back(row_of(result));
  write_runs_file(folder / "runs.csv", rows);
  test_claims(folder);
  const SensitivityOutcome outcome = write_sensitivity({folder, folder, source("experiments/report/plots"), ""});
  CHECK(outcome.sweeps == 1);
  CHECK(outcome.flips.size() == 3);
  const fs::path out = folder / "sensitivity";
  CHECK(contents(out / "flips.csv") ==
        "claim,key,below,above,from,to\n"
        "varying-faster,work_per_tick,5,10,FAILS,HOLDS\n"
        "varying-faster,work_per_tick,20,100,HOLDS,FAILS\n"
        "fragile-drop,work_per_tick,10,20,FAILS,HOLDS\n");
  const std::string csv = contents(out / "sensitivity.csv");
  CHECK(csv.starts_with("key,value,setting,planner,runs,success_rate,success_without_contact_rate,time_mean,"));
  CHECK_THAT(csv, Catch::Matchers::Contains("work_per_tick,5,dynamic-map1,slow,4,100,75,11.5,"));
  CHECK_THAT(contents(out / "verdicts.csv"),
             Catch::Matchers::Contains("fast-faster,work_per_tick,100,dynamic-map1,HOLDS\n"));
  CHECK_THAT(contents(out / "flips.tex"),
             Catch::Matchers::Contains("\\texttt{varying-faster} & \\texttt{work\\_per\\_tick} & \\texttt{FHHF}"));
  CHECK_THAT(contents(out / "sensitivity.md"),
             Catch::Matchers::Contains("| fast-faster | dynamic-map1 | HOLDS | HOLDS | HOLDS | HOLDS | none |"));
  for (const std::string setting : {"dynamic-map1", "sweep-moving-map1-50"}) {
    CHECK(fs::file_size(out / "figures" / ("work-per-tick-" + setting + ".pdf")) > 0);
    CHECK(fs::file_size(out / "figures" / ("work-per-tick-" + setting + ".svg")) > 0);
  }
  CHECK_THAT(contents(out / "COLUMNS.md"), Catch::Matchers::Contains("## flips.csv"));
  CHECK_THAT(contents(out / "figures" / "figures.tex"),
             Catch::Matchers::Contains("sensitivity/figures/work-per-tick-dynamic-map1.pdf"));
  fs::remove_all(folder);
}

TEST_CASE("the paper gets the sensitivity section, its figures and its table, within the text's width",
          "[sensitivity][paper]") {
  if (!find_program("gnuplot") || !find_program("pdflatex")) {
    WARN("gnuplot or pdflatex is not installed: the paper is not built");
    return;
  }
  const fs::path folder = fresh_folder("sensitivity-paper");
  std::vector<RunRow> rows;
  for (const RunResult& result : sweep_runs()) rows.push_back(row_of(result));
  write_runs_file(folder / "runs.csv", rows);
  test_claims(folder);
  write_sensitivity({folder, folder, source("experiments/report/plots"), ""});
  // The same sweep as if run under the thesis's conditions too: its figures and table stand
  // in the same paper, under their own paths and labels.
  const fs::path preset = folder / "thesis-conditions";
  fs::create_directories(preset);
  fs::copy_file(folder / "runs.csv", preset / "runs.csv");
  write_sensitivity({preset, folder, source("experiments/report/plots"), "thesis-conditions/"});
  CHECK_THAT(contents(preset / "sensitivity/figures/figures.tex"),
             Catch::Matchers::Contains("{thesis-conditions/sensitivity/figures/work-per-tick-dynamic-map1.pdf}") &&
                 Catch::Matchers::Contains("\\label{fig:sensitivity-work-per-tick-dynamic-map1-thesis-conditions}"));
  CHECK_THAT(contents(preset / "sensitivity/flips.tex"),
             Catch::Matchers::Contains("\\label{table:flips-thesis-conditions}"));
  ReportOptions report;
  report.folder = folder;
  report.thesis_reference = folder;  // the claims, whose table the paper's text refers to
  write_report(report);
  build_paper({folder, source("paper")});
  const std::string log = contents(folder / "paper/replan.log");
  CHECK_THAT(log, Catch::Matchers::Contains("sensitivity/flips.tex") &&
                      Catch::Matchers::Contains("sensitivity/figures/work-per-tick-sweep-moving-map1-50.pdf"));
  CHECK_THAT(log,
             Catch::Matchers::Contains("thesis-conditions/sensitivity/flips.tex") &&
                 Catch::Matchers::Contains("thesis-conditions/sensitivity/figures/work-per-tick-dynamic-map1.pdf"));
  CHECK_THAT(log, !Catch::Matchers::Contains("There were undefined references") &&
                      !Catch::Matchers::Contains("multiply defined") && !Catch::Matchers::Contains("Overfull \\hbox"));
  fs::remove_all(folder);
}
