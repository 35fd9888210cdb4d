#include "experiments/report/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "geometry/base/random.h"

namespace replan::experiments {
namespace {

// Twice the smaller tail of the exact distribution of the doubled rank sum (mid-ranks times
// two are whole numbers) over the 2^n equally likely sign patterns, counted by dynamic
// programming over the ranks.
double exact_two_sided_p(const std::vector<std::uint64_t>& doubled_ranks, std::uint64_t doubled_w_plus) {
  const std::uint64_t total = std::accumulate(doubled_ranks.begin(), doubled_ranks.end(), std::uint64_t{0});
  std::vector<std::uint64_t> patterns(total + 1, 0);  // patterns[s]: sign patterns whose positive ranks sum to s
  patterns[0] = 1;
  std::uint64_t reach = 0;
  for (const std::uint64_t rank : doubled_ranks) {
    reach += rank;
    for (std::uint64_t sum = reach; sum >= rank; --sum) patterns[sum] += patterns[sum - rank];
  }
  std::uint64_t at_most = 0, at_least = 0;
  for (std::uint64_t sum = 0; sum <= total; ++sum) {
    if (sum <= doubled_w_plus) at_most += patterns[sum];
    if (sum >= doubled_w_plus) at_least += patterns[sum];
  }
  const double all = std::ldexp(1.0, static_cast<int>(doubled_ranks.size()));
  return std::min(1.0, 2 * static_cast<double>(std::min(at_most, at_least)) / all);
}

// The q-quantile of sorted values, interpolated linearly between order statistics
// (Hyndman and Fan's type 7, the default of R and NumPy).
double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

void check_bootstrap_settings(const BootstrapSettings& settings) {
  if (settings.resamples < 1 || !(settings.confidence > 0 && settings.confidence < 1)) {
    throw std::invalid_argument("bootstrap needs at least one resample and a confidence in (0, 1)");
  }
}

// The (1 ± confidence) / 2 quantiles of the resampled statistics.
ConfidenceInterval percentile_interval(std::vector<double> statistics, double confidence) {
  std::ranges::sort(statistics);
  const double tail = (1 - confidence) / 2;
  return ConfidenceInterval{quantile_of_sorted(statistics, tail), quantile_of_sorted(statistics, 1 - tail)};
}

}  // namespace

std::optional<double> mean(std::span<const double> values) {
  if (values.empty()) return std::nullopt;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

std::optional<double> sample_std(std::span<const double> values) {
  if (values.size() < 2) return std::nullopt;
  const double average = *mean(values);
  double squares = 0;
  for (const double value : values) squares += (value - average) * (value - average);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

std::optional<double> median(std::span<const double> values) {
  if (values.empty()) return std::nullopt;
  std::vector<double> sorted(values.begin(), values.end());
  std::ranges::sort(sorted);
  return quantile_of_sorted(sorted, 0.5);
}

std::optional<ConfidenceInterval> bootstrap_mean_interval(std::span<const double> values,
                                                          const BootstrapSettings& settings) {
  if (values.empty()) return std::nullopt;
  check_bootstrap_settings(settings);
  Random random(settings.seed);
  std::vector<double> means;
  means.reserve(static_cast<std::size_t>(settings.resamples));
  for (int resample = 0; resample < settings.resamples; ++resample) {
    double sum = 0;
    for (std::size_t i = 0; i < values.size(); ++i) sum += values[random.below(values.size())];
    means.push_back(sum / static_cast<double>(values.size()));
  }
  return percentile_interval(std::move(means), settings.confidence);
}

std::optional<ConfidenceInterval> bootstrap_two_sample_interval(std::span<const double> first,
                                                                std::span<const double> second, bool paired,
                                                                const TwoSampleStatistic& statistic,
                                                                const BootstrapSettings& settings) {
  if (paired && first.size() != second.size()) throw std::invalid_argument("a paired bootstrap needs paired samples");
  if (first.empty() || second.empty()) return std::nullopt;
  check_bootstrap_settings(settings);
  Random random(settings.seed);
  std::vector<double> statistics;
  statistics.reserve(static_cast<std::size_t>(settings.resamples));
  std::vector<double> resampled_first(first.size());
  std::vector<double> resampled_second(second.size());
  for (int resample = 0; resample < settings.resamples; ++resample) {
    if (paired) {
      for (std::size_t i = 0; i < first.size(); ++i) {
        const std::size_t pair = random.below(first.size());
        resampled_first[i] = first[pair];
        resampled_second[i] = second[pair];
      }
    } else {
      for (double& value : resampled_first) value = first[random.below(first.size())];
      for (double& value : resampled_second) value = second[random.below(second.size())];
    }
    statistics.push_back(statistic(resampled_first, resampled_second));
  }
  return percentile_interval(std::move(statistics), settings.confidence);
}

std::optional<WilcoxonResult> wilcoxon_signed_rank(std::span<const double> first, std::span<const double> second) {
  if (first.size() != second.size()) throw std::invalid_argument("the Wilcoxon signed-rank test needs paired samples");
  WilcoxonResult result;
  result.pairs = first.size();
  std::vector<double> differences;
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (first[i] != second[i]) differences.push_back(first[i] - second[i]);
  }
  result.nonzero = differences.size();
  if (differences.empty()) return std::nullopt;
  std::ranges::sort(differences, {}, [](double d) { return std::abs(d); });
  // Ranks 1..n by absolute difference; a run of ties shares the mean of its ranks.
  double tie_correction = 0;
  std::vector<std::uint64_t> doubled_ranks;
  std::uint64_t doubled_w_plus = 0;
  for (std::size_t begin = 0; begin < differences.size();) {
    std::size_t end = begin + 1;
    while (end < differences.size() && std::abs(differences[end]) == std::abs(differences[begin])) ++end;
    const double shared_rank = static_cast<double>(begin + 1 + end) / 2;
    for (std::size_t i = begin; i < end; ++i) {
      doubled_ranks.push_back(begin + 1 + end);
      if (differences[i] > 0) {
        result.w_plus += shared_rank;
        doubled_w_plus += begin + 1 + end;
      }
    }
    const auto ties = static_cast<double>(end - begin);
    tie_correction += ties * ties * ties - ties;
    begin = end;
  }
  const auto n = static_cast<double>(differences.size());
  const double expected = n * (n + 1) / 4;
  const double variance = n * (n + 1) * (2 * n + 1) / 24 - tie_correction / 48;
  result.z = (result.w_plus - expected) / std::sqrt(variance);
  result.exact = differences.size() <= wilcoxon_exact_max_n;
  result.p_two_sided =
      result.exact ? exact_two_sided_p(doubled_ranks, doubled_w_plus) : std::erfc(std::abs(result.z) / std::sqrt(2.0));
  return result;
}

}  // namespace replan::experiments
