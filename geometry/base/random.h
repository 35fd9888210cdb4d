// The one random-number generator of replan: xoshiro256** seeded through SplitMix64, with
// its own conversions to doubles and integers. The standard library's distributions are
// implementation-defined, so they would make a seeded run differ between compilers;
// these do not.
#pragma once

#include <cstdint>
#include <initializer_list>

namespace replan {

class Random {
 public:
  explicit Random(std::uint64_t seed);
  // A stream of its own for each tuple of keys (scenario seed, run index, a purpose tag):
  // streams for different keys are statistically independent.
  static Random stream(std::initializer_list<std::uint64_t> keys);

  std::uint64_t next();
  // Uniform in [0, 1), 53 random bits.
  double uniform01();
  // Uniform in [low, high).
  double uniform(double low, double high);
  // Uniform in {0, ..., count - 1}; count > 0. Unbiased (Lemire's method).
  std::uint64_t below(std::uint64_t count);
  bool chance(double probability) { return uniform01() < probability; }
  // Exponentially distributed with the given mean.
  double exponential(double mean);

 private:
  std::uint64_t state_[4];
};

}  // namespace replan
