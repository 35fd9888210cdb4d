// Planners ranked by one value, best first, ties sharing the best rank (1, 1, 3).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace replan::experiments {

struct RankedValue {
  std::string planner;
  double value = 0;
  std::size_t rank = 1;  // 1 is best; ties share the best rank of the tie (1, 1, 3)
};

// A stable sort: tied planners keep their given order.
std::vector<RankedValue> ranked(std::vector<RankedValue> values, bool lower_is_better);

}  // namespace replan::experiments
