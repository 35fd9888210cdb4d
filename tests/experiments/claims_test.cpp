// The claims' evaluation on hand-made runs (tests/data/claims/), whose verdicts follow from
// how the runs were made:
//   m1, runs 0..9: base takes 10 + i s and 1000 + 100 i collision checks; half 0.5 x base,
//     band 1.55 x, twice 2 x, same 1 x, each with base's C.C.; calm 30 + 0.5 i s.
//   m2, runs 0..9: base 10 + i s, half 1.2 x base (slower on this map).
//   s30, s40, s50, runs 0..9: adv reaches the goal in all of s30, all but run 9 of s40
//     and none of s50; steady in all of them.
// A paired resample of runs where a = k x b for every run has a ratio of means of exactly
// k (sum k b / sum b), so those intervals are [k, k]. calm = 25 + base / 2, so the
// deviations' ratio is 1/2 in every resample but one drawing a single run ten times
// (0 / 0 = 1, probability 10^-9).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "experiments/report/claims_evaluation.h"
#include "experiments/report/claims_reader.h"
#include "experiments/report/claims_writers.h"
#include "experiments/report/report.h"
#include "experiments/report/report_thesis.h"
#include "experiments/runner/experiment_runs_file.h"
#include "geometry/base/file_error.h"
#include "planners/catalogue/planner_catalogue.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using namespace replan::experiments;
using replan::test_support::contents;
using replan::test_support::fresh_folder;
using replan::test_support::source;
using Verdict = ClaimResult::Verdict;
using Outcome = ClaimComparison::Outcome;

namespace {

std::vector<ClaimResult> fixture_results() {
  std::vector<RunResult> runs = read_run_results(source("tests/data/claims/runs-maps.csv"));
  const std::vector<RunResult> sweep = read_run_results(source("tests/data/claims/runs-sweep.csv"));
  runs.insert(runs.end(), sweep.begin(), sweep.end());
  return evaluate_claims(read_claims(source("tests/data/claims/claims.toml")), runs);
}

const ClaimResult& result(const std::vector<ClaimResult>& results, const std::string& id) {
  for (const ClaimResult& candidate : results) {
    if (candidate.claim.id == id) return candidate;
  }
  FAIL("no claim " << id);
  throw std::logic_error("unreachable");
}

std::string claims_error(const std::string& text) {
  const fs::path folder = fresh_folder("claims-reader");
  const fs::path file = folder / "claims.toml";
  std::ofstream(file, std::ios::binary) << text;
  std::string message = "no error";
  try {
    read_claims(file);
  } catch (const replan::FileError& error) {
    message = error.what();
  }
  fs::remove_all(folder);
  return message;
}

constexpr const char* good_head = "[[claim]]\nid = \"x\"\nsection = \"1\"\nwords = \"w\"\nmetric = \"time\"\n";

}  // namespace

TEST_CASE("the two-sample bootstrap: pairs drawn together, samples on their own", "[claims]") {
  const std::vector<double> first{1, 2, 3};
  const std::vector<double> second{2, 4, 6};
  const TwoSampleStatistic ratio = [](std::span<const double> a, std::span<const double> b) {
    return claim_ratio(*mean(a), *mean(b));
  };
  // Paired, every resample keeps second = 2 x first: the ratio of means is 1/2 in each.
  const auto paired = bootstrap_two_sample_interval(first, second, true, ratio);
  CHECK(paired->low == Approx(0.5));
  CHECK(paired->high == Approx(0.5));
  // Unpaired, a resample may draw 3 from first and 2 from second (ratio 3/2) or 1 and 6
  // (1/6): the interval lies within those and spans 1/2.
  const auto unpaired = bootstrap_two_sample_interval(first, second, false, ratio);
  CHECK(unpaired->low < 0.5);
  CHECK(unpaired->high > 0.5);
  CHECK(unpaired->low >= 1.0 / 6);
  CHECK(unpaired->high <= 1.5);
  CHECK_FALSE(bootstrap_two_sample_interval({}, second, false, ratio));
  CHECK_THROWS_AS(bootstrap_two_sample_interval(first, std::vector<double>{1, 2}, true, ratio), std::invalid_argument);
  CHECK(claim_ratio(0, 0) == 1);
  CHECK(std::isinf(claim_ratio(1, 0)));
}

TEST_CASE("a claim of less time holds when every run's ratio is below 1, with the exact paired test", "[claims]") {
  const auto results = fixture_results();
  const ClaimResult& claim = result(results, "less-holds");
  CHECK(claim.verdict == Verdict::holds);
  REQUIRE(claim.comparisons.size() == 1);
  const ClaimComparison& comparison = claim.comparisons[0];
  CHECK(comparison.paired);
  CHECK(comparison.a_values == 10);
  CHECK(*comparison.effect == Approx(0.5));
  CHECK(comparison.interval->low == Approx(0.5));
  CHECK(comparison.interval->high == Approx(0.5));
  // All ten differences negative and distinct: W+ = 0, p = 2 / 2^10.
  REQUIRE(comparison.test);
  CHECK(comparison.test->exact);
  CHECK(comparison.test->w_plus == 0);
  CHECK(comparison.test->p_two_sided == Approx(2.0 / 1024));
  CHECK(claim.settings_held == std::vector<std::string>{"m1"});
}

TEST_CASE("a claim that holds on one map only is PARTLY, naming that map", "[claims]") {
  const auto results = fixture_results();
  const ClaimResult& claim = result(results, "one-map");
  CHECK(claim.verdict == Verdict::partly);
  CHECK(claim.settings_held == std::vector<std::string>{"m1"});
  REQUIRE(claim.comparisons.size() == 2);
  CHECK(claim.comparisons[1].setting == "m2");
  CHECK(*claim.comparisons[1].effect == Approx(1.2));
  CHECK(claim.comparisons[1].outcome == Outcome::fails);
}

TEST_CASE("a tie does not hold: an interval that reaches the threshold fails the claim", "[claims]") {
  const auto results = fixture_results();
  const ClaimResult& time_tie = result(results, "tie");
  CHECK(time_tie.verdict == Verdict::fails);
  CHECK(time_tie.comparisons[0].interval->low == 1);
  CHECK(time_tie.comparisons[0].interval->high == 1);
  CHECK_FALSE(time_tie.comparisons[0].test);  // no difference is nonzero
  CHECK(time_tie.settings_held.empty());
  CHECK(result(results, "cc-tie").verdict == Verdict::fails);
  // 0.5 is below 1 but not below the claim's 0.4.
  CHECK(result(results, "threshold").verdict == Verdict::fails);
}

TEST_CASE("a ratio claim holds inside its band and fails outside it", "[claims]") {
  const auto results = fixture_results();
  CHECK(result(results, "band-inside").verdict == Verdict::holds);
  CHECK(*result(results, "band-inside").comparisons[0].effect == Approx(1.55));
  CHECK(result(results, "band-outside").verdict == Verdict::fails);
  CHECK(*result(results, "band-outside").comparisons[0].effect == Approx(2));
  CHECK(result(results, "greater").verdict == Verdict::holds);
}

TEST_CASE("a claim of smaller spread compares sample deviations, without a paired test", "[claims]") {
  const auto results = fixture_results();
  const ClaimResult& claim = result(results, "spread");
  CHECK(claim.verdict == Verdict::holds);
  CHECK(*claim.comparisons[0].effect == Approx(0.5));
  CHECK(claim.comparisons[0].interval->high == Approx(0.5));
  CHECK_FALSE(claim.comparisons[0].test);
}

TEST_CASE("pooled settings are one comparison, matched planners pair by position, missing runs are no data",
          "[claims]") {
  const auto results = fixture_results();
  const ClaimResult& pooled = result(results, "pooled");
  REQUIRE(pooled.comparisons.size() == 1);
  CHECK(pooled.comparisons[0].setting == "m1 + m2");
  CHECK(pooled.comparisons[0].a_values == 20);
  // (0.5 + 1.2) x 145 over 2 x 145.
  CHECK(*pooled.comparisons[0].effect == Approx(0.85));

  const ClaimResult& matched = result(results, "matched");
  REQUIRE(matched.comparisons.size() == 2);
  CHECK(matched.comparisons[0].b == "base");
  CHECK(matched.comparisons[0].outcome == Outcome::holds);
  CHECK(matched.comparisons[1].a == "band");
  CHECK(matched.comparisons[1].b == "same");
  CHECK(matched.comparisons[1].outcome == Outcome::fails);
  CHECK(matched.verdict == Verdict::partly);
  CHECK(matched.settings_held.empty());

  const ClaimResult& missing = result(results, "no-data");
  CHECK(missing.verdict == Verdict::no_data);
  CHECK(missing.comparisons[0].outcome == Outcome::no_data);
  CHECK_FALSE(missing.comparisons[0].interval);
}

TEST_CASE("a drop compares a planner's success with its baseline setting, unpaired", "[claims]") {
  const auto results = fixture_results();
  const ClaimResult& claim = result(results, "drop-partly");
  REQUIRE(claim.comparisons.size() == 4);
  for (const ClaimComparison& comparison : claim.comparisons) {
    CHECK_FALSE(comparison.paired);
    CHECK_FALSE(comparison.test);
    CHECK(comparison.b_setting == "s30");
  }
  // adv in s40: 90 % against 100 %; a third of the resamples draw no failure, so the
  // interval reaches 1: not a clear drop.
  CHECK(claim.comparisons[0].setting == "s40");
  CHECK(claim.comparisons[0].a == "adv");
  CHECK(*claim.comparisons[0].effect == Approx(0.9));
  CHECK(claim.comparisons[0].interval->high == 1);
  CHECK(claim.comparisons[0].outcome == Outcome::fails);
  CHECK(claim.comparisons[1].a == "steady");  // 100 % in each: a tie
  CHECK(claim.comparisons[1].outcome == Outcome::fails);
  // adv in s50: nothing against everything.
  CHECK(claim.comparisons[2].setting == "s50");
  CHECK(claim.comparisons[2].a == "adv");
  CHECK(claim.comparisons[2].interval->high == 0);
  CHECK(claim.comparisons[2].outcome == Outcome::holds);
  CHECK(claim.comparisons[3].outcome == Outcome::fails);
  CHECK(claim.verdict == Verdict::partly);
  CHECK(claim.settings_held.empty());
  CHECK(result(results, "drop-holds").verdict == Verdict::holds);
}

TEST_CASE("the same runs give the same intervals, whatever the order of runs.csv", "[claims]") {
  std::vector<RunResult> runs = read_run_results(source("tests/data/claims/runs-sweep.csv"));
  const std::vector<Claim> claims = read_claims(source("tests/data/claims/claims.toml"));
  const auto first = evaluate_claims(claims, runs);
  std::ranges::reverse(runs);
  const auto second = evaluate_claims(claims, runs);
  const auto& a = result(first, "drop-partly").comparisons[0].interval;
  const auto& b = result(second, "drop-partly").comparisons[0].interval;
  CHECK(a->low == b->low);
  CHECK(a->high == b->high);
}

TEST_CASE("a bad claims file is refused naming its line and the problem", "[claims]") {
  using Catch::Matchers::Contains;
  CHECK_THAT(
      claims_error(std::string(good_head) + "kind = \"less\"\na = \"x\"\nb = \"y\"\nsettings = \"m\"\nbogus = 1\n"),
      Contains("claims.toml:10: unknown key 'bogus'"));
  CHECK_THAT(claims_error(std::string(good_head) + "kind = \"fewer\"\n"), Contains(":6: kind 'fewer' is none of"));
  CHECK_THAT(claims_error(std::string(good_head) + "kind = \"ratio\"\na = \"x\"\nb = \"y\"\nsettings = \"m\"\n"
                                                   "ratio = 1.5\n"),
             Contains(":1: claim needs tolerance"));
  CHECK_THAT(claims_error(std::string(good_head) + "kind = \"drop\"\na = \"x\"\nsettings = \"m\"\nb = \"y\"\n"),
             Contains(":9: b does not belong here"));
  CHECK_THAT(claims_error(std::string(good_head) +
                          "kind = \"less\"\na = [\"x\", \"z\"]\nb = \"y\"\nsettings = \"m\"\nmatched = true\n"),
             Contains(":10: matched needs a and b of the same length"));
  CHECK_THAT(claims_error(std::string(good_head) + "kind = \"less\"\na = [\"x\", \"x\"]\n"),
             Contains(":7: a names 'x' twice"));
  CHECK_THAT(claims_error(std::string(good_head) + "kind = \"less\"\na = \"x\"\nb = \"y\"\nsettings = \"m\"\n" +
                          good_head + "kind = \"less\"\na = \"x\"\nb = \"y\"\nsettings = \"m\"\n"),
             Contains(":10: claim id 'x' is used twice"));
  CHECK_THAT(claims_error("title = 1\n"), Contains(":1: unknown key 'title'"));
  CHECK_THAT(claims_error("[[claim]\n"), Contains("claims.toml:1:"));
}

namespace {

// Every planner a bundled claims file names is one of ours, every setting one of the thesis's.
void check_names(const std::vector<Claim>& claims) {
  const ThesisReference thesis(source("data/reference"));
  for (const Claim& claim : claims) {
    INFO(claim.id);
    for (const auto* names : {&claim.a, &claim.b}) {
      for (const std::string& planner : *names) CHECK(replan::planners::find_planner(planner));
    }
    for (const std::string& setting : claim.settings) CHECK(thesis.for_scenario(setting));
    if (claim.baseline) CHECK(thesis.for_scenario(*claim.baseline));
  }
}

}  // namespace

TEST_CASE("the thesis's claims file reads, names our planners and the thesis's settings", "[claims]") {
  const std::vector<Claim> claims = read_claims(source("data/reference/claims.toml"));
  CHECK(claims.size() >= 15);
  check_names(claims);
}

TEST_CASE("replan report writes claims.csv, a section of summary.md and claims.tex", "[claims]") {
  const fs::path folder = fresh_folder("claims-report");
  fs::copy_file(source("tests/data/claims/runs-maps.csv"), folder / "runs.csv");
  ReportOptions options;
  options.folder = folder;
  options.thesis_reference = source("tests/data/claims");
  write_report(options);
  const std::string csv = contents(folder / "claims.csv");
  CHECK(csv.starts_with("claim,section,verdict,"));
  CHECK_THAT(csv,
             Catch::Matchers::Contains("one-map,1,PARTLY,time,less,mean time to goal of a / of b < 1,m2,half,base"));
  const std::string markdown = contents(folder / "summary.md");
  CHECK_THAT(markdown, Catch::Matchers::Contains("## The thesis's claims in our runs"));
  CHECK_THAT(markdown, Catch::Matchers::Contains("| one-map | 1 | “half is faster than base on both maps” |"));
  // runs-maps.csv has no sweep: the drops have no data, listed as claims but not as comparisons.
  CHECK_THAT(markdown,
             Catch::Matchers::Contains(
                 "| drop-holds | 4 | “adv loses success at 50” | S.R. in the setting / in s30 < 1 | **NO DATA** |"));
  CHECK_THAT(markdown, !Catch::Matchers::Contains("| drop-holds | s50 |"));
  CHECK_THAT(markdown,
             Catch::Matchers::Contains("| less-holds | m1 | half | base | 0.50 | 0.50 – 0.50 | 10 | 0.002 | holds |"));
  CHECK_THAT(contents(folder / "claims.tex"), Catch::Matchers::Contains("\\begin{longtable}"));
  // COLUMNS.md describes claims.csv's columns, in its order.
  std::string header;
  for (const ColumnEntry& column : claims_file_dictionary()) header += (header.empty() ? "" : ",") + column.name;
  CHECK(csv.starts_with(header + "\n"));
  CHECK_THAT(contents(folder / "COLUMNS.md"), Catch::Matchers::Contains("## claims.csv"));
  fs::remove_all(folder);
}

TEST_CASE("the thesis's conclusion against today's planners reads and names our planners and settings", "[claims]") {
  const std::vector<Claim> claims = read_claims(source("data/reference/today-claims.toml"));
  CHECK(claims.size() >= 4);
  check_names(claims);
}

TEST_CASE("success without contact is a metric: the share of runs that reached the goal untouched", "[claims]") {
  // Worked by hand: in every one of 10 paired runs a reaches the goal untouched, b only in
  // the even ones, so a's share is 100 % and b's 50 %: a / b = 2. No resample can give b
  // more than a, and one with b at 100 % (all ten draws even) is rarer than 1 in 1000, so
  // the interval lies above 1.
  std::vector<RunResult> runs;
  for (int run = 0; run < 10; ++run) {
    for (const char* planner : {"a", "b"}) {
      RunResult result;
      result.record.scenario = "s";
      result.record.planner = planner;
      result.record.run = run;
      result.record.success = true;
      result.record.success_without_contact = planner[0] == 'a' || run % 2 == 0;
      result.record.time_to_goal = 10;
      runs.push_back(result);
    }
  }
  const fs::path folder = fresh_folder("claims-untouched");
  std::ofstream(folder / "claims.toml", std::ios::binary)
      << "[[claim]]\nid = \"u\"\nsection = \"5\"\nwords = \"w\"\nmetric = \"success_without_contact_rate\"\n"
         "kind = \"greater\"\na = \"a\"\nb = \"b\"\nsettings = [\"s\"]\n";
  const std::vector<ClaimResult> results = evaluate_claims(read_claims(folder / "claims.toml"), runs);
  REQUIRE(results.size() == 1);
  REQUIRE(results[0].comparisons.size() == 1);
  CHECK(results[0].comparisons[0].effect == 2);
  CHECK(results[0].verdict == Verdict::holds);
  fs::remove_all(folder);
}
