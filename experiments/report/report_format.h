// Numbers as the report's tables print them, rounded as the thesis's tables are.
#pragma once

#include <string>

namespace replan::experiments {

// `decimals` digits after the point: fixed(6.6213, 2) is "6.62".
std::string fixed(double value, int decimals);
// A percentage with at most one decimal: "99", "99.5".
std::string percent_text(double percent);
// A mean count, rounded to a whole number: "23502".
std::string count_text(double count);
// A p-value with two significant digits, "<0.001" below that.
std::string p_value_text(double p);

}  // namespace replan::experiments
