// The fit of the thesis's machine: known constants recovered from synthetic rows, and the
// non-negative solution where the free one would go negative, worked by hand, and the
// per-map rates and residuals summed by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "experiments/report/thesis_cost_fit.h"

using replan::experiments::cost_fit_rates;
using replan::experiments::CostFit;
using replan::experiments::CostFitRate;
using replan::experiments::CostFitRow;
using replan::experiments::fit_relative_nonnegative;
using replan::experiments::write_cost_fit_latex;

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

TEST_CASE("the fit's rates and residuals per map are the thesis's sums over its time", "[report][fit]") {
  CostFit fit;
  fit.seconds_per = {0, 20e-6, 30e-6};
  // Map 1: the thesis did 400 checks and 40 look-ups in 4 s, the model takes 5 s; the
  // residuals are -1/2 and -1/6, so their root mean square is sqrt(10/72) = 37 %.
  CostFitRow first{.scenario = "dynamic-map1", .planner = "a", .map = 1};
  first.thesis_checks = 100, first.thesis_lookups = 10, first.thesis_time = 1, first.model_time = 1.5;
  CostFitRow second = first;
  second.planner = "b";
  second.thesis_checks = 300, second.thesis_lookups = 30, second.thesis_time = 3, second.model_time = 3.5;
  fit.rows = {first, second};

  const std::vector<CostFitRate> rates = cost_fit_rates(fit);
  REQUIRE(rates.size() == 2);  // map 2 has no row
  CHECK(rates[0].map == 1);
  CHECK(rates[0].counter == "C.C.");
  CHECK(rates[0].thesis_per_second == Approx(100));
  CHECK(rates[0].model_per_second == Approx(80));
  CHECK(rates[0].rms_residual == Approx(std::sqrt(10.0 / 72)));
  CHECK(rates[1].counter == "N.N.");
  CHECK(rates[1].thesis_per_second == Approx(10));
  CHECK(rates[1].model_per_second == Approx(8));

  const std::filesystem::path file = std::filesystem::temp_directory_path() / "replan-cost-fit-rates.tex";
  write_cost_fit_latex(fit, file);
  std::ifstream in(file);
  const std::string tex((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_THAT(tex, Catch::Contains("1 & C.C. & 100 & 80 & 37\\,\\%") &&
                      Catch::Contains("1 & N.N. & 10 & 8 & 37\\,\\%") &&
                      Catch::Contains("20\\,$\\mu$s a rectangle tested"));
  std::filesystem::remove(file);
}
