// block_nth_element against std::nth_element itself: the arrangement of every element, not
// only the one selected, over every short sequence of a few values and over long random
// ones that take the block loop, with and without ties.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <catch2/catch.hpp>

#include "geometry/base/random.h"
#include "geometry/nearest/block_nth_element.h"

using replan::Random;
using replan::geometry::block_nth_element;

namespace {

// The tag tells apart elements of equal keys, so that any difference in where they land shows.
struct Tagged {
  double key;
  std::size_t tag;
};

std::vector<Tagged> tagged(const std::vector<double>& keys) {
  std::vector<Tagged> elements;
  for (std::size_t i = 0; i < keys.size(); ++i) elements.push_back({keys[i], i});
  return elements;
}

// The tags in the order std::nth_element and block_nth_element leave them.
std::vector<std::size_t> tags_after(std::vector<Tagged> elements, std::size_t nth, bool by_blocks) {
  const auto nth_position = elements.begin() + static_cast<std::ptrdiff_t>(nth);
  if (by_blocks) {
    block_nth_element(elements.begin(), nth_position, elements.end(), [](const Tagged& e) { return e.key; });
  } else {
    std::nth_element(elements.begin(), nth_position, elements.end(),
                     [](const Tagged& a, const Tagged& b) { return a.key < b.key; });
  }
  std::vector<std::size_t> tags;
  for (const Tagged& element : elements) tags.push_back(element.tag);
  return tags;
}

bool same_arrangement(const std::vector<double>& keys, std::size_t nth) {
  return tags_after(tagged(keys), nth, true) == tags_after(tagged(keys), nth, false);
}

}  // namespace

TEST_CASE("block_nth_element arranges every short sequence of four values as std::nth_element", "[nearest]") {
  std::size_t checked = 0;
  for (std::size_t length = 1; length <= 8; ++length) {
    std::vector<std::size_t> digits(length, 0);
    while (true) {
      const std::vector<double> keys(digits.begin(), digits.end());
      for (std::size_t nth = 0; nth <= length; ++nth) {
        if (!same_arrangement(keys, nth)) FAIL("differs on a sequence of length " << length << ", nth " << nth);
        ++checked;
      }
      std::size_t digit = 0;
      while (digit < length && digits[digit] == 3) digits[digit++] = 0;
      if (digit == length) break;
      ++digits[digit];
    }
  }
  CHECK(checked > 500000);
}

TEST_CASE("block_nth_element arranges long sequences as std::nth_element", "[nearest]") {
  Random random(20261217);
  // Around and far past two blocks, where the block loop starts to run.
  const std::size_t lengths[] = {127, 128, 129, 130, 131, 200, 257, 1000, 4099, 20000};
  for (const std::size_t length : lengths) {
    for (int shape = 0; shape < 5; ++shape) {
      std::vector<double> keys(length);
      for (std::size_t i = 0; i < length; ++i) {
        switch (shape) {
          case 0:
            keys[i] = random.uniform(-1, 1);
            break;  // distinct
          case 1:
            keys[i] = static_cast<double>(random.below(3));
            break;  // heavy ties
          case 2:
            keys[i] = static_cast<double>(i);
            break;  // sorted
          case 3:
            keys[i] = -static_cast<double>(i);
            break;  // reversed
          default:
            keys[i] = static_cast<double>(std::min(i, length - i) + random.below(2));
            break;  // organ pipe
        }
      }
      INFO("length " << length << ", shape " << shape);
      for (const std::size_t nth : {std::size_t{0}, length / 2, length - 1, random.below(length), length}) {
        INFO("nth " << nth);
        CHECK(same_arrangement(keys, nth));
      }
    }
  }
}

TEST_CASE("block_nth_element arranges every median of random lengths as std::nth_element", "[nearest]") {
  Random random(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t length = 1 + random.below(600);
    const std::size_t distinct = 1 + random.below(trial % 2 == 0 ? 4 : 1000);
    std::vector<double> keys(length);
    for (double& key : keys) key = static_cast<double>(random.below(distinct));
    INFO("trial " << trial << ", length " << length);
    CHECK(same_arrangement(keys, length / 2));
  }
}

// McIlroy's adversary ("A killer adversary for quicksort", 1999) decides each comparison
// as std::nth_element runs, so as to make its pivots poor; the values it commits to are an
// input on which introselect exhausts its 2 log2(n) partitions and falls back to heap
// selection, which block_nth_element must reach at the same point.
TEST_CASE("block_nth_element matches std::nth_element where introselect falls back to heap selection", "[nearest]") {
  for (const std::size_t length : {100, 1000, 5000}) {
    const std::size_t undecided = length;
    std::vector<std::size_t> value(length, undecided);
    std::size_t decided = 0;
    std::size_t candidate = 0;
    const auto adversary = [&](std::size_t a, std::size_t b) {
      if (value[a] == undecided && value[b] == undecided) value[a == candidate ? a : b] = decided++;
      if (value[a] == undecided) {
        candidate = a;
      } else if (value[b] == undecided) {
        candidate = b;
      }
      return value[a] < value[b];
    };
    std::vector<std::size_t> order(length);
    for (std::size_t i = 0; i < length; ++i) order[i] = i;
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(length / 2), order.end(), adversary);
    for (std::size_t& v : value) {
      if (v == undecided) v = decided++;
    }
    const std::vector<double> keys(value.begin(), value.end());
    INFO("length " << length);
    CHECK(same_arrangement(keys, length / 2));
    // Far more comparisons than the n log2(n) of any run that partitions well.
    std::size_t comparisons = 0;
    std::vector<Tagged> elements = tagged(keys);
    std::nth_element(elements.begin(), elements.begin() + static_cast<std::ptrdiff_t>(length / 2), elements.end(),
                     [&comparisons](const Tagged& a, const Tagged& b) {
                       ++comparisons;
                       return a.key < b.key;
                     });
    CHECK(comparisons > length * static_cast<std::size_t>(std::__lg(length)));
  }
}
