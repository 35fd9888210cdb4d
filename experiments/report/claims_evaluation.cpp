#include "experiments/report/claims_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace replan::experiments {
namespace {

// Each (scenario, planner)'s finished runs by run index.
using RunsByIndex = std::map<int, const RunRecord*>;
using RunIndex = std::map<std::pair<std::string, std::string>, RunsByIndex>;

RunIndex index_runs(const std::vector<RunResult>& runs) {
  RunIndex index;
  for (const RunResult& run : runs) {
    if (run.ok()) index[{run.record.scenario, run.record.planner}][run.record.run] = &run.record;
  }
  return index;
}

// A run's value of the metric; time (and its spread) only for a run that reached the goal.
std::optional<double> value_of(ClaimMetric metric, const RunRecord& run) {
  switch (metric) {
    case ClaimMetric::time:
    case ClaimMetric::time_std:
      return run.success ? run.time_to_goal : std::nullopt;
    case ClaimMetric::collision_checks:
      return static_cast<double>(run.collision_checks);
    case ClaimMetric::lookups:
      return static_cast<double>(run.lookups);
    case ClaimMetric::success_rate:
      return run.success ? 100.0 : 0.0;  // so that the mean is the S.R. in percent
    case ClaimMetric::success_without_contact_rate:
      return run.success_without_contact ? 100.0 : 0.0;
  }
  return std::nullopt;
}

const RunsByIndex& runs_of(const RunIndex& index, const std::string& scenario, const std::string& planner) {
  static const RunsByIndex none;
  const auto found = index.find({scenario, planner});
  return found == index.end() ? none : found->second;
}

struct Samples {
  std::vector<double> a;
  std::vector<double> b;
};

// The runs of a and b with the same scenario and run index where both have a value.
Samples paired_samples(const RunIndex& index, ClaimMetric metric, const std::vector<std::string>& settings,
                       const std::string& a, const std::string& b) {
  Samples samples;
  for (const std::string& setting : settings) {
    const RunsByIndex& theirs = runs_of(index, setting, b);
    for (const auto& [run, record] : runs_of(index, setting, a)) {
      const auto other = theirs.find(run);
      if (other == theirs.end()) continue;
      const std::optional<double> mine = value_of(metric, *record);
      const std::optional<double> its = value_of(metric, *other->second);
      if (!mine || !its) continue;
      samples.a.push_back(*mine);
      samples.b.push_back(*its);
    }
  }
  return samples;
}

std::vector<double> values_of(const RunIndex& index, ClaimMetric metric, const std::string& setting,
                              const std::string& planner) {
  std::vector<double> values;
  for (const auto& [run, record] : runs_of(index, setting, planner)) {
    if (const std::optional<double> value = value_of(metric, *record)) values.push_back(*value);
  }
  return values;
}

TwoSampleStatistic statistic_of(ClaimMetric metric) {
  if (metric == ClaimMetric::time_std) {
    return [](std::span<const double> a, std::span<const double> b) {
      return claim_ratio(*sample_std(a), *sample_std(b));
    };
  }
  return [](std::span<const double> a, std::span<const double> b) { return claim_ratio(*mean(a), *mean(b)); };
}

ClaimComparison::Outcome decide(const Claim& claim, const ConfidenceInterval& interval) {
  bool holds = false;
  switch (claim.kind) {
    case ClaimKind::less:
    case ClaimKind::drop:
      holds = interval.high < claim.threshold;
      break;
    case ClaimKind::greater:
      holds = interval.low > claim.threshold;
      break;
    case ClaimKind::ratio:
      holds = interval.low <= claim.ratio + claim.tolerance && interval.high >= claim.ratio - claim.tolerance;
      break;
  }
  return holds ? ClaimComparison::Outcome::holds : ClaimComparison::Outcome::fails;
}

ClaimComparison compare(const Claim& claim, const Samples& samples, bool paired, const BootstrapSettings& bootstrap) {
  ClaimComparison comparison;
  comparison.paired = paired;
  comparison.a_values = samples.a.size();
  comparison.b_values = samples.b.size();
  if (samples.a.size() < claim_minimum_values || samples.b.size() < claim_minimum_values) return comparison;
  const TwoSampleStatistic statistic = statistic_of(claim.metric);
  comparison.effect = statistic(samples.a, samples.b);
  comparison.interval = bootstrap_two_sample_interval(samples.a, samples.b, paired, statistic, bootstrap);
  if (paired && claim.metric != ClaimMetric::time_std) comparison.test = wilcoxon_signed_rank(samples.a, samples.b);
  comparison.outcome = decide(claim, *comparison.interval);
  return comparison;
}

std::string joined(const std::vector<std::string>& settings) {
  std::string text;
  for (const std::string& setting : settings) text += (text.empty() ? "" : " + ") + setting;
  return text;
}

// The (a, b) pairs a claim compares: a[i] with b[i] when matched, else every a with every b.
std::vector<std::pair<std::string, std::string>> planner_pairs(const Claim& claim) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 0; i < claim.a.size(); ++i) {
    if (claim.kind == ClaimKind::drop) {
      pairs.emplace_back(claim.a[i], claim.a[i]);
    } else if (claim.matched) {
      pairs.emplace_back(claim.a[i], claim.b[i]);
    } else {
      for (const std::string& b : claim.b) pairs.emplace_back(claim.a[i], b);
    }
  }
  return pairs;
}

ClaimResult evaluate(const Claim& claim, const RunIndex& index, const BootstrapSettings& bootstrap) {
  ClaimResult result;
  result.claim = claim;
  std::vector<std::vector<std::string>> groups;
  if (claim.pooled) {
    groups.push_back(claim.settings);
  } else {
    for (const std::string& setting : claim.settings) groups.push_back({setting});
  }
  for (const std::vector<std::string>& group : groups) {
    const std::string setting = joined(group);
    bool group_held = true;
    bool group_has_data = false;
    for (const auto& [a, b] : planner_pairs(claim)) {
      ClaimComparison comparison;
      if (claim.kind == ClaimKind::drop) {
        const Samples samples{values_of(index, claim.metric, setting, a),
                              values_of(index, claim.metric, *claim.baseline, a)};
        comparison = compare(claim, samples, false, bootstrap);
        comparison.b_setting = *claim.baseline;
      } else {
        comparison = compare(claim, paired_samples(index, claim.metric, group, a, b), true, bootstrap);
        comparison.b_setting = setting;
      }
      comparison.setting = setting;
      comparison.a = a;
      comparison.b = b;
      if (comparison.outcome != ClaimComparison::Outcome::no_data) {
        group_has_data = true;
        group_held = group_held && comparison.outcome == ClaimComparison::Outcome::holds;
      }
      result.comparisons.push_back(std::move(comparison));
    }
    if (group_has_data && group_held) result.settings_held.push_back(setting);
  }
  const auto count = [&](ClaimComparison::Outcome outcome) {
    return std::ranges::count(result.comparisons, outcome, &ClaimComparison::outcome);
  };
  const auto held = count(ClaimComparison::Outcome::holds);
  const auto failed = count(ClaimComparison::Outcome::fails);
  if (held + failed == 0) {
    result.verdict = ClaimResult::Verdict::no_data;
  } else if (failed == 0) {
    result.verdict = ClaimResult::Verdict::holds;
  } else if (held == 0) {
    result.verdict = ClaimResult::Verdict::fails;
  } else {
    result.verdict = ClaimResult::Verdict::partly;
  }
  return result;
}

}  // namespace

double claim_ratio(double x, double y) {
  if (y == 0) return x == 0 ? 1.0 : std::numeric_limits<double>::infinity();
  return x / y;
}

std::vector<ClaimResult> evaluate_claims(const std::vector<Claim>& claims, const std::vector<RunResult>& runs,
                                         const BootstrapSettings& bootstrap) {
  const RunIndex index = index_runs(runs);
  std::vector<ClaimResult> results;
  for (const Claim& claim : claims) results.push_back(evaluate(claim, index, bootstrap));
  return results;
}

std::array<std::size_t, 4> verdict_counts(const std::vector<ClaimResult>& results) {
  std::array<std::size_t, 4> counts{};
  for (const ClaimResult& result : results) ++counts[static_cast<std::size_t>(result.verdict)];
  return counts;
}

std::string verdict_name(ClaimResult::Verdict verdict) {
  switch (verdict) {
    case ClaimResult::Verdict::holds:
      return "HOLDS";
    case ClaimResult::Verdict::fails:
      return "FAILS";
    case ClaimResult::Verdict::partly:
      return "PARTLY";
    case ClaimResult::Verdict::no_data:
      return "NO DATA";
  }
  return {};
}

std::string outcome_name(ClaimComparison::Outcome outcome) {
  switch (outcome) {
    case ClaimComparison::Outcome::holds:
      return "holds";
    case ClaimComparison::Outcome::fails:
      return "fails";
    case ClaimComparison::Outcome::no_data:
      return "no data";
  }
  return {};
}

}  // namespace replan::experiments
