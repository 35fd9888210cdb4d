#include "geometry/base/random.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using replan::Random;

TEST_CASE("xoshiro256** seeded by SplitMix64 gives the published sequence", "[random]") {
  // SplitMix64 from seed 0 gives 0xe220a8397b1dcdaf first (Vigna's reference
  // splitmix64.c); xoshiro256**'s first output is rotl(s1 * 5, 7) * 9 of that state.
  Random random(0);
  const std::uint64_t s1 = 0x6e789e6aa1b965f4ULL;  // SplitMix64's second output from 0
  const std::uint64_t product = s1 * 5;
  const std::uint64_t expected = ((product << 7) | (product >> 57)) * 9;
  CHECK(random.next() == expected);
}

TEST_CASE("streams are reproducible and distinct", "[random]") {
  Random a = Random::stream({1, 2, 3});
  Random b = Random::stream({1, 2, 3});
  Random c = Random::stream({1, 2, 4});
  Random d = Random::stream({2, 1, 3});
  for (int i = 0; i < 100; ++i) {
    const auto value = a.next();
    CHECK(value == b.next());
    CHECK(value != c.next());
    CHECK(value != d.next());
  }
}

TEST_CASE("conversions cover their ranges uniformly", "[random]") {
  Random random(7);
  constexpr int draws = 200'000;
  std::vector<int> buckets(10, 0);
  double exponential_sum = 0;
  for (int i = 0; i < draws; ++i) {
    const double u = random.uniform01();
    REQUIRE(u >= 0);
    REQUIRE(u < 1);
    ++buckets[random.below(10)];
    exponential_sum += random.exponential(2.0);
  }
  // Each bucket expects 20,000 with a standard deviation of about 134: 6 sigma.
  for (const int count : buckets) CHECK(std::abs(count - draws / 10) < 800);
  CHECK(std::abs(exponential_sum / draws - 2.0) < 0.03);
}
