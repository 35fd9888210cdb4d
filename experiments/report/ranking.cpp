#include "experiments/report/ranking.h"

#include <algorithm>

namespace replan::experiments {

std::vector<RankedValue> ranked(std::vector<RankedValue> values, bool lower_is_better) {
  std::ranges::stable_sort(values, [lower_is_better](const RankedValue& a, const RankedValue& b) {
    return lower_is_better ? a.value < b.value : a.value > b.value;
  });
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i].rank = (i > 0 && values[i].value == values[i - 1].value) ? values[i - 1].rank : i + 1;
  }
  return values;
}

}  // namespace replan::experiments
