// The statistics of the reports: location and spread, a bootstrap confidence interval of
// the mean and the paired Wilcoxon signed-rank test. Each returns nullopt where the
// statistic is undefined (too few values), so a report shows an empty cell, never a 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace replan::experiments {

std::optional<double> mean(std::span<const double> values);
// The sample standard deviation (divisor n - 1), as the thesis's "±"; needs two values.
std::optional<double> sample_std(std::span<const double> values);
// The middle value, or the mean of the two middle values.
std::optional<double> median(std::span<const double> values);

struct ConfidenceInterval {
  double low = 0;
  double high = 0;
};

struct BootstrapSettings {
  int resamples = 2000;
  double confidence = 0.95;
  // Fixed, so that a report of the same runs is the same report.
  std::uint64_t seed = 2009;
};

// The percentile bootstrap interval of the mean: `resamples` resamples of the values with
// replacement, drawn with Random(seed), and the (1 ± confidence) / 2 quantiles of
// their means, interpolated linearly between order statistics.
std::optional<ConfidenceInterval> bootstrap_mean_interval(std::span<const double> values,
                                                          const BootstrapSettings& settings = {});

struct WilcoxonResult {
  std::size_t pairs = 0;    // pairs given
  std::size_t nonzero = 0;  // pairs with a nonzero difference: the test's n
  double w_plus = 0;        // sum of the ranks of the positive differences
  double z = 0;             // > 0 when the first sample tends to be larger
  double p_two_sided = 1;
};

// The paired Wilcoxon signed-rank test of first[i] against second[i] (same length), with
// the normal approximation: zero differences are dropped (Wilcoxon's method), tied
// absolute differences share their mean rank and reduce the variance by
// sum(t^3 - t) / 48, no continuity correction. nullopt when no difference is nonzero.
std::optional<WilcoxonResult> wilcoxon_signed_rank(std::span<const double> first, std::span<const double> second);

}  // namespace replan::experiments
