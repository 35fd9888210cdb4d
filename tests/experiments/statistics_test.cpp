#include "experiments/report/statistics.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "geometry/base/random.h"

using namespace replan::experiments;

// Expected values are computed by hand; those marked "python3" were computed with an
// independent Python transcription of the textbook formulas (and, for the bootstrap, of
// xoshiro256** as planners/random.cpp documents it), with plain floats.

TEST_CASE("mean, sample standard deviation and median of a small sample", "[statistics]") {
  const std::vector<double> values{2, 4, 4, 4, 5, 5, 7, 9};
  CHECK(*mean(values) == 5);
  // Squared deviations sum to 32; sqrt(32 / 7).
  CHECK(*sample_std(values) == Approx(2.138089935299395).epsilon(1e-14));
  CHECK(*median(values) == 4.5);
  CHECK(*median(std::vector<double>{3, 1, 2}) == 2);
}

TEST_CASE("undefined statistics are empty, never 0", "[statistics]") {
  const std::vector<double> none;
  const std::vector<double> one{6.62};
  CHECK_FALSE(mean(none));
  CHECK_FALSE(median(none));
  CHECK_FALSE(sample_std(one));
  CHECK_FALSE(bootstrap_mean_interval(none));
  CHECK(*mean(one) == 6.62);
}

TEST_CASE("the bootstrap interval of the mean", "[statistics]") {
  SECTION("a constant sample has a point interval") {
    const auto interval = bootstrap_mean_interval(std::vector<double>{3, 3, 3});
    CHECK(interval->low == 3);
    CHECK(interval->high == 3);
  }
  SECTION("two values: a quarter of the resample means are each extreme, so both quantiles are extremes") {
    const auto interval = bootstrap_mean_interval(std::vector<double>{0, 1});
    CHECK(interval->low == 0);
    CHECK(interval->high == 1);
  }
  SECTION("matches an independent transcription draw for draw (python3)") {
    const std::vector<double> values{6.5, 7.25, 6.0, 8.5, 6.75};
    const auto interval = bootstrap_mean_interval(values);
    CHECK(interval->low == Approx(6.35).epsilon(1e-12));
    CHECK(interval->high == Approx(7.8).epsilon(1e-12));
  }
  SECTION("is the same every time, and narrows with the confidence") {
    const std::vector<double> values{1, 5, 2, 8, 3, 9, 4};
    const auto first = bootstrap_mean_interval(values);
    const auto again = bootstrap_mean_interval(values);
    CHECK(first->low == again->low);
    CHECK(first->high == again->high);
    BootstrapSettings narrow;
    narrow.confidence = 0.5;
    const auto inner = bootstrap_mean_interval(values, narrow);
    CHECK(inner->low >= first->low);
    CHECK(inner->high <= first->high);
    CHECK(first->low < *mean(values));
    CHECK(*mean(values) < first->high);
  }
}

TEST_CASE("the Wilcoxon signed-rank test: z from the normal approximation, p exact at small n", "[statistics]") {
  SECTION("Hollander and Wolfe's depression scores: no ties, no zeros") {
    const std::vector<double> x{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
    const std::vector<double> y{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
    // Differences ranked by size: the negative ones (-0.08, -0.147) have ranks 2 and 3,
    // so W+ = 45 - 5 = 40; mean 9 * 10 / 4 = 22.5, variance 9 * 10 * 19 / 24 = 71.25,
    // z = 17.5 / sqrt(71.25), p = erfc(z / sqrt 2).
    const auto test = wilcoxon_signed_rank(x, y);
    CHECK(test->pairs == 9);
    CHECK(test->nonzero == 9);
    CHECK(test->w_plus == 40);
    CHECK(test->z == Approx(17.5 / std::sqrt(71.25)).epsilon(1e-12));
    // Exact: W+ >= 40 exactly when the negative ranks sum to at most 5, which 10 of the
    // 512 subsets of {1..9} do ({}, 1, 2, 3, 12, 4, 13, 5, 14, 23); p = 2 * 10 / 512.
    CHECK(test->exact);
    CHECK(test->p_two_sided == 20.0 / 512);
  }
  SECTION("a zero difference is dropped and tied differences share their rank") {
    // Differences 0, 1, 2, 3, 4, -4: n = 5, ranks 1, 2, 3, 4.5, 4.5, W+ = 10.5; mean 7.5;
    // variance 5 * 6 * 11 / 24 - (2^3 - 2) / 48 = 13.625.
    const std::vector<double> x{1, 2, 3, 4, 5, 6};
    const std::vector<double> y{1, 1, 1, 1, 1, 10};
    const auto test = wilcoxon_signed_rank(x, y);
    CHECK(test->pairs == 6);
    CHECK(test->nonzero == 5);
    CHECK(test->w_plus == 10.5);
    CHECK(test->z == Approx(3 / std::sqrt(13.625)).epsilon(1e-12));
    // Exact over the doubled mid-ranks {2, 4, 6, 9, 9} (sum 30): 2 W+ = 21, and 8 of the
    // 32 subsets sum to at most 30 - 21 = 9 ({}, 2, 4, 6, 9, 9, 2+4, 2+6): p = 2 * 8 / 32.
    CHECK(test->exact);
    CHECK(test->p_two_sided == 0.5);
  }
  SECTION("the issue's case: five paired runs, all one way") {
    // Only one of the 32 sign patterns reaches W+ = 15: p = 2 / 32, not the
    // approximation's 0.043.
    const std::vector<double> x{2, 3, 4, 5, 6};
    const std::vector<double> y{1, 1, 1, 1, 1};
    const auto test = wilcoxon_signed_rank(x, y);
    CHECK(test->p_two_sided == 0.0625);
    CHECK(test->z == Approx(7.5 / std::sqrt(13.75)).epsilon(1e-12));
  }
  SECTION("above the exact limit, p is from z") {
    // Differences 1..60, the first 20 negative: W+ = sum(21..60) = 1620, mean 915,
    // variance 60 * 61 * 121 / 24 = 18452.5.
    std::vector<double> x, y;
    for (int d = 1; d <= 60; ++d) {
      x.push_back(d <= 20 ? 0 : d);
      y.push_back(d <= 20 ? d : 0);
    }
    const auto test = wilcoxon_signed_rank(x, y);
    CHECK_FALSE(test->exact);
    CHECK(test->w_plus == 1620);
    const double z = 705 / std::sqrt(18452.5);
    CHECK(test->z == Approx(z).epsilon(1e-12));
    CHECK(test->p_two_sided == Approx(std::erfc(z / std::sqrt(2.0))).epsilon(1e-12));
  }
  SECTION("the sign of z tells which sample is larger; p does not") {
    const std::vector<double> x{1, 2, 3, 4, 5, 6};
    const std::vector<double> y{1, 1, 1, 1, 1, 10};
    const auto forward = wilcoxon_signed_rank(x, y);
    const auto backward = wilcoxon_signed_rank(y, x);
    CHECK(forward->z == Approx(-backward->z));
    CHECK(forward->p_two_sided == Approx(backward->p_two_sided));
  }
  SECTION("no nonzero difference: no test") {
    const std::vector<double> same{1, 2, 3};
    CHECK_FALSE(wilcoxon_signed_rank(same, same));
    CHECK_FALSE(wilcoxon_signed_rank(std::vector<double>{}, std::vector<double>{}));
  }
}

// Every sign pattern of the nonzero differences' absolute values, ranked from scratch
// with mid-ranks: the fraction whose W+ is at least as far from its mean as the observed.
static double enumerated_p(const std::vector<double>& differences) {
  std::vector<double> magnitudes;
  for (const double d : differences) {
    if (d != 0) magnitudes.push_back(std::abs(d));
  }
  std::vector<double> ranks(magnitudes.size());
  for (std::size_t i = 0; i < magnitudes.size(); ++i) {
    double below = 0, equal = 0;
    for (const double m : magnitudes) {
      below += m < magnitudes[i];
      equal += m == magnitudes[i];
    }
    ranks[i] = below + (equal + 1) / 2;
  }
  double observed = 0, all = 0;
  std::size_t k = 0;
  for (const double d : differences) {
    if (d == 0) continue;
    if (d > 0) observed += ranks[k];
    all += ranks[k];
    ++k;
  }
  const double centre = all / 2;
  std::size_t as_extreme = 0;
  const std::size_t patterns = std::size_t{1} << ranks.size();
  for (std::size_t pattern = 0; pattern < patterns; ++pattern) {
    double w = 0;
    for (std::size_t i = 0; i < ranks.size(); ++i) {
      if (pattern >> i & 1) w += ranks[i];
    }
    as_extreme += std::abs(w - centre) >= std::abs(observed - centre) - 1e-9;
  }
  return static_cast<double>(as_extreme) / static_cast<double>(patterns);
}

TEST_CASE("the exact Wilcoxon p agrees with enumerating every sign pattern, ties and zeros included", "[statistics]") {
  replan::Random random(2024);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + random.below(14);
    std::vector<double> x(n), y(n, 0);
    // Small integers, so that ties and zeros are common.
    for (double& value : x) value = static_cast<double>(random.below(9)) - 4;
    std::vector<double> differences = x;
    const auto test = wilcoxon_signed_rank(x, y);
    if (!test) continue;
    CAPTURE(trial, n);
    CHECK(test->exact);
    CHECK(test->p_two_sided == Approx(enumerated_p(differences)).epsilon(1e-12));
  }
}
