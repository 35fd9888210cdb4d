// The statistics of the reports: location and spread, a bootstrap confidence interval of
// the mean and the paired Wilcoxon signed-rank test. Each returns nullopt where the
// statistic is undefined (too few values), so a report shows an empty cell, never a 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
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

// A statistic of two samples, such as the ratio of their means.
using TwoSampleStatistic = std::function<double(std::span<const double>, std::span<const double>)>;

// The percentile bootstrap interval of statistic(first, second), as above. Paired (the
// same length, first[i] and second[i] from one run): each resample draws pair indices
// with replacement. Unpaired: each resample draws first's values, then second's, each
// with replacement from its own. nullopt when either sample is empty.
std::optional<ConfidenceInterval> bootstrap_two_sample_interval(std::span<const double> first,
                                                                std::span<const double> second, bool paired,
                                                                const TwoSampleStatistic& statistic,
                                                                const BootstrapSettings& settings = {});

struct WilcoxonResult {
  std::size_t pairs = 0;    // pairs given
  std::size_t nonzero = 0;  // pairs with a nonzero difference: the test's n
  double w_plus = 0;        // sum of the ranks of the positive differences
  double z = 0;             // > 0 when the first sample tends to be larger (normal approximation)
  double p_two_sided = 1;
  bool exact = false;  // p from the exact distribution (n <= wilcoxon_exact_max_n), else from z
};

// Up to this n the p-value is exact; 2^50 sign patterns are still counted exactly in a
// uint64, and the normal approximation is within about 1e-3 of the exact p well before.
inline constexpr std::size_t wilcoxon_exact_max_n = 50;

// The paired Wilcoxon signed-rank test of first[i] against second[i] (same length). Zero
// differences are dropped (Wilcoxon's method) and tied absolute differences share their
// mean rank (mid-ranks). For n <= wilcoxon_exact_max_n nonzero differences, p is exact:
// the permutation distribution of W+ over all 2^n sign patterns of those mid-ranks
// (conditional on the ties, as in Hollander and Wolfe, and R's coin package), two-sided as
// twice the smaller tail, at most 1. Above it, p is from z: the normal approximation whose
// variance is reduced by sum(t^3 - t) / 48 for ties, no continuity correction. z is given
// either way. nullopt when no difference is nonzero.
std::optional<WilcoxonResult> wilcoxon_signed_rank(std::span<const double> first, std::span<const double> second);

}  // namespace replan::experiments
