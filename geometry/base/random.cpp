#include "geometry/base/random.h"

#include <cmath>

namespace replan {
namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// -Wpedantic knows no 128-bit integers; GCC and Clang have them.
__extension__ typedef unsigned __int128 Wide;

std::uint64_t rotate_left(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

Random::Random(std::uint64_t seed) {
  for (auto& word : state_) word = splitmix64(seed);
}

Random Random::stream(std::initializer_list<std::uint64_t> keys) {
  std::uint64_t mixed = 0x243f6a8885a308d3ULL;  // any fixed start
  for (const std::uint64_t key : keys) {
    std::uint64_t state = mixed ^ key;
    mixed = splitmix64(state);
  }
  return Random(mixed);
}

std::uint64_t Random::next() {
  const std::uint64_t result = rotate_left(state_[1] * 5, 7) * 9;
  const std::uint64_t shifted = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= shifted;
  state_[3] = rotate_left(state_[3], 45);
  return result;
}

double Random::uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Random::uniform(double low, double high) { return low + (high - low) * uniform01(); }

std::uint64_t Random::below(std::uint64_t count) {
  std::uint64_t x = next();
  Wide product = static_cast<Wide>(x) * count;
  auto low = static_cast<std::uint64_t>(product);
  if (low < count) {
    const std::uint64_t threshold = -count % count;
    while (low < threshold) {
      x = next();
      product = static_cast<Wide>(x) * count;
      low = static_cast<std::uint64_t>(product);
    }
  }
  return static_cast<std::uint64_t>(product >> 64);
}

double Random::exponential(double mean) { return -mean * std::log1p(-uniform01()); }

}  // namespace replan
