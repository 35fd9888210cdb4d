// The fit of the thesis's machine: known constants recovered from synthetic rows, and the
// non-negative solution where the free one would go negative, worked by hand.
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "experiments/report/thesis_cost_fit.h"

using replan::experiments::fit_relative_nonnegative;

TEST_CASE("the fit recovers the constants that made exact synthetic times", "[report][fit]") {
  const std::array<double, 3> truth{2e-6, 5e-7, 1e-6};
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> cells(1e4, 1e6), rectangles(1e4, 5e6), points(1e3, 1e6);
  std::vector<std::array<double, 3>> a;
  std::vector<double> y;
  for (int row = 0; row < 30; ++row) {
    a.push_back({cells(random), rectangles(random), points(random)});
    y.push_back(a.back()[0] * truth[0] + a.back()[1] * truth[1] + a.back()[2] * truth[2]);
  }
  const std::array<double, 3> fitted = fit_relative_nonnegative(a, y);
  for (std::size_t j = 0; j < 3; ++j) CHECK(fitted[j] == Approx(truth[j]).epsilon(1e-9));
}

TEST_CASE("a constant the free fit would make negative is held at 0", "[report][fit]") {
  // y falls as the second column grows, so the free fit gives it a negative constant. With
  // it at 0 (the third column is all 0 and cannot be fitted), minimising
  // sum (1 - x0 / y)^2 gives x0 = sum(1/y) / sum(1/y^2) = 3.5 / 5.25 = 2/3.
  const std::vector<std::array<double, 3>> a{{1, 1, 0}, {1, 2, 0}, {1, 3, 0}};
  const std::vector<double> y{2, 1, 0.5};
  const std::array<double, 3> fitted = fit_relative_nonnegative(a, y);
  CHECK(fitted[0] == Approx(2.0 / 3));
  CHECK(fitted[1] == 0);
  CHECK(fitted[2] == 0);
}

TEST_CASE("a fit without a usable row is refused", "[report][fit]") {
  CHECK_THROWS_AS(fit_relative_nonnegative({{1, 2, 3}}, {0}), std::invalid_argument);
  CHECK_THROWS_AS(fit_relative_nonnegative({{1, 2, 3}}, {1, 2}), std::invalid_argument);
}
