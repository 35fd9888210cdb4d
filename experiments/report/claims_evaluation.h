// The thesis's claims decided on the runs of one experiment (any runs.csv: a report of
// several presets evaluates once per preset's runs). Each claim is a set of comparisons,
// one per (setting, a, b), each the ratio of a statistic with its 95 % percentile
// bootstrap interval and, where the two planners' runs share obstacle motion (the same
// scenario and run index), the paired Wilcoxon signed-rank test.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "experiments/report/claim.h"
#include "experiments/report/statistics.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {

struct ClaimComparison {
  enum class Outcome { holds, fails, no_data };
  std::string setting;  // a scenario, or the pooled ones joined by " + "
  std::string a;
  std::string b;          // for a drop, a again (in the baseline setting)
  std::string b_setting;  // where b's values come from: setting, or the drop's baseline
  bool paired = false;
  std::size_t a_values = 0;  // values on each side (the pairs, when paired)
  std::size_t b_values = 0;
  std::optional<double> effect;  // the statistic of a over that of b
  std::optional<ConfidenceInterval> interval;
  std::optional<WilcoxonResult> test;  // paired, and a statistic that is a mean
  Outcome outcome = Outcome::no_data;
};

struct ClaimResult {
  enum class Verdict { holds, fails, partly, no_data };
  Claim claim;
  // Over the comparisons with data: holds when all hold, fails when none does, partly
  // otherwise; no_data when no comparison has data.
  Verdict verdict = Verdict::no_data;
  std::vector<std::string> settings_held;  // settings where every comparison with data holds
  std::vector<ClaimComparison> comparisons;
};

// At least this many values on each side for a comparison to have data.
inline constexpr std::size_t claim_minimum_values = 2;

// The ratio x / y of two statistics, with 0 / 0 = 1 (nothing against nothing is no
// difference) and x / 0 = infinity for x > 0, so that every resample has a ratio.
double claim_ratio(double x, double y);

std::vector<ClaimResult> evaluate_claims(const std::vector<Claim>& claims, const std::vector<RunResult>& runs,
                                         const BootstrapSettings& bootstrap = {});

// How many claims have each verdict, indexed by ClaimResult::Verdict.
std::array<std::size_t, 4> verdict_counts(const std::vector<ClaimResult>& results);

std::string verdict_name(ClaimResult::Verdict verdict);      // "HOLDS", "FAILS", "PARTLY", "NO DATA"
std::string outcome_name(ClaimComparison::Outcome outcome);  // "holds", "fails", "no data"

}  // namespace replan::experiments
