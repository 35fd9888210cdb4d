// Strict decimal parsing shared by every reader of numbers in text files.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace replan {

struct ParsedDecimal {
  std::optional<double> value;  // the double nearest to the decimal, when it is one
  std::string problem;          // why it is not, e.g. "'1.5x' is not a number"
};

// The whole of `text` must be one finite decimal number; NaN and infinities are refused,
// as is anything outside the range of a double.
ParsedDecimal parse_finite_decimal(std::string_view text);

}  // namespace replan
