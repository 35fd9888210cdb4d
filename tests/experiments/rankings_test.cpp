#include "experiments/report/report_rankings.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"
#include "experiments/runner/experiment_runs_file.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using namespace replan::experiments;
using replan::test_support::source;

namespace {

std::vector<RankingComparison> fixture_rankings() {
  const auto rows = replan::experiments::read_run_results(source("tests/data/experiments/runs-rankings.csv"));
  const auto summary = replan::experiments::summarize(rows, std::nullopt);
  const replan::experiments::ThesisReference thesis(source("tests/data/reference-small"));
  return replan::experiments::compare_rankings(summary, thesis);
}

std::vector<std::string> names(const std::vector<replan::experiments::RankedValue>& values) {
  std::vector<std::string> planners;
  for (const auto& value : values) planners.push_back(value.planner + "#" + std::to_string(value.rank));
  return planners;
}

const RankedPair& pair(const RankingComparison& comparison, const std::string& better, const std::string& worse) {
  for (const RankedPair& candidate : comparison.pairs) {
    if (candidate.better == better && candidate.worse == worse) return candidate;
  }
  FAIL("no pair " << better << ", " << worse);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("Kendall's tau-b of small rankings, by hand", "[rankings]") {
  using replan::experiments::kendall_tau_b;
  CHECK(*kendall_tau_b({1, 2, 3}, {10, 20, 30}) == Approx(1));
  CHECK(*kendall_tau_b({1, 2, 3}, {3, 2, 1}) == Approx(-1));
  // Pairs: (0,1) (0,2) (0,3) concordant, (1,3) discordant, (1,2) tied in the first,
  // (2,3) in the second: (3 - 1) / sqrt(5 * 5).
  CHECK(*kendall_tau_b({1, 2, 2, 3}, {1, 3, 2, 2}) == Approx(0.4));
  CHECK_FALSE(kendall_tau_b({100, 100, 100}, {1, 2, 3}));
  CHECK_FALSE(kendall_tau_b({1}, {1}));
  CHECK_THROWS_AS(kendall_tau_b({1, 2}, {1}), std::invalid_argument);
}

// runs-rankings.csv against the made-up reference of tests/data/reference-small, in
// dynamic-map1. The thesis (reference) ran DRRT-noadv too, which our runs lack, and we ran
// rrt, which it lacks: neither is ranked.
//   planner     thesis time, S.R.   ours: times (mean), successes
//   multistage   6, 100             9, 11 (10), 2 of 2
//   rrt-epn      8,  90             6, 8 (7), 2 of 2
//   drrt-adv    20,  90             30 (30), 1 of 2
//   mprrt-adv   15,  80             14, 16 (15), 2 of 2
TEST_CASE("the thesis's rankings against ours, pair by pair", "[rankings]") {
  const std::vector<RankingComparison> comparisons = fixture_rankings();
  // dynamic-map1 and the sweep's two counts, each by time and by success rate.
  REQUIRE(comparisons.size() == 6);
  const RankingComparison& time = comparisons[0];
  const RankingComparison& success = comparisons[1];
  CHECK(time.scenario == "dynamic-map1");
  CHECK(time.measure == RankedMeasure::time_to_goal);
  CHECK(success.measure == RankedMeasure::success_rate);
  CHECK(comparisons[2].scenario == "sweep-moving-map1-10");

  CHECK(time.planners == std::vector<std::string>{"multistage", "rrt-epn", "drrt-adv", "mprrt-adv"});
  CHECK(names(time.thesis) == std::vector<std::string>{"multistage#1", "rrt-epn#2", "mprrt-adv#3", "drrt-adv#4"});
  CHECK(names(time.ours) == std::vector<std::string>{"rrt-epn#1", "multistage#2", "mprrt-adv#3", "drrt-adv#4"});
  // Six pairs, all strict in the thesis; only multistage < rrt-epn is reversed, and our
  // intervals [9, 11] and [6, 8] are disjoint, so clearly.
  CHECK(time.pairs.size() == 6);
  CHECK(time.thesis_ties == 0);
  CHECK(time.held() == 5);
  const RankedPair& first = pair(time, "multistage", "rrt-epn");
  CHECK(first.ours == RankedPair::Verdict::reversed);
  CHECK(first.clear == std::optional(true));
  CHECK(pair(time, "mprrt-adv", "drrt-adv").ours == RankedPair::Verdict::holds);
  CHECK(*time.kendall_tau_b == Approx(4.0 / 6));

  // By success rate the thesis ties rrt-epn and drrt-adv at 90; ours has multistage,
  // rrt-epn and mprrt-adv at 100 and drrt-adv at 50.
  CHECK(names(success.thesis) == std::vector<std::string>{"multistage#1", "rrt-epn#2", "drrt-adv#2", "mprrt-adv#4"});
  CHECK(names(success.ours) == std::vector<std::string>{"multistage#1", "rrt-epn#1", "mprrt-adv#1", "drrt-adv#4"});
  CHECK(success.thesis_ties == 1);
  CHECK(success.pairs.size() == 5);
  CHECK(success.held() == 1);  // multistage > drrt-adv
  CHECK(pair(success, "multistage", "rrt-epn").ours == RankedPair::Verdict::tied);
  CHECK(pair(success, "drrt-adv", "mprrt-adv").ours == RankedPair::Verdict::reversed);
  CHECK_FALSE(pair(success, "drrt-adv", "mprrt-adv").clear);  // intervals are for time only
  // In the thesis's row order (multistage, rrt-epn, drrt-adv, mprrt-adv): one concordant
  // pair, one discordant, five untied in the thesis, three in ours: 0 / sqrt(15).
  CHECK(*success.kendall_tau_b == Approx(0).margin(1e-12));

  // At 20 moving obstacles drrt-adv never reached the goal and the reference has no
  // value for it: multistage alone is ranked by time.
  const RankingComparison& sweep_time = comparisons[4];
  CHECK(sweep_time.scenario == "sweep-moving-map1-20");
  CHECK(names(sweep_time.ours) == std::vector<std::string>{"multistage#1"});
  CHECK(sweep_time.pairs.empty());
  CHECK_FALSE(sweep_time.kendall_tau_b);
}

TEST_CASE("the rankings in summary.md and as LaTeX", "[rankings]") {
  const std::vector<RankingComparison> comparisons = fixture_rankings();
  std::ostringstream markdown;
  replan::experiments::write_rankings_markdown(comparisons, markdown);
  const std::string text = markdown.str();
  CHECK_THAT(text, Catch::Contains("### dynamic-map1: table 4.1 (dynamic environment, map 1)"));
  CHECK_THAT(text, Catch::Contains("**time to goal**: 5 of 6 pairs hold; tau-b 0.67."));
  CHECK_THAT(text, Catch::Contains("- thesis: multistage (6.00 s) < rrt-epn (8.00 s) < mprrt-adv (15.00 s) < "
                                   "drrt-adv (20.00 s)\n"));
  CHECK_THAT(text, Catch::Contains("- reversed: thesis multistage < rrt-epn, ours rrt-epn < multistage (clear)\n"));
  CHECK_THAT(text, Catch::Contains("**success rate**: 1 of 5 pairs hold (1 tied in the thesis); tau-b 0.00."));
  CHECK_THAT(text, Catch::Contains("- ours: multistage (100 %) = rrt-epn (100 %) = mprrt-adv (100 %) > drrt-adv "
                                   "(50 %)\n"));
  CHECK_THAT(text, Catch::Contains("- reversed: thesis drrt-adv > mprrt-adv, ours mprrt-adv > drrt-adv\n"));
  CHECK_THAT(text,
             Catch::Contains("- tied in ours: multistage = rrt-epn, multistage = mprrt-adv, rrt-epn = mprrt-adv\n"));

  const fs::path file = fs::temp_directory_path() / ("replan-rankings-" + std::to_string(::getpid()) + ".tex");
  replan::experiments::write_rankings_latex(comparisons, file);
  std::ifstream in(file);
  const std::string latex{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  fs::remove(file);
  CHECK_THAT(latex,
             Catch::Contains("\\label{table:rankings-time}") && Catch::Contains("\\label{table:rankings-success}"));
  // Columns: dynamic-map1, sweep-moving-map1-10, sweep-moving-map1-20.
  CHECK_THAT(latex, Catch::Contains("\\begin{tabular}{lccc}"));
  CHECK_THAT(latex, Catch::Contains("\\texttt{\\detokenize{multistage}} & 1/2 & 1/1 & 1/1 \\\\"));
  CHECK_THAT(latex, Catch::Contains("\\texttt{\\detokenize{drrt-adv}} & 4/4 & 2/2 & -- \\\\"));
  CHECK_THAT(latex, Catch::Contains("pairs held & 5/6 & 1/1 & 0/0 \\\\"));
  CHECK_THAT(latex, Catch::Contains("\\texttt{\\detokenize{multistage}} & 1/1 & 1/1 & 1/1 \\\\"));
  CHECK_THAT(latex, Catch::Contains("pairs held & 1/5 & 0/0 & 0/0 \\\\"));
}
