#include "geometry/base/parse_decimal.h"

#include <charconv>
#include <cmath>

namespace replan {

ParsedDecimal parse_finite_decimal(std::string_view text) {
  const std::string quoted = "'" + std::string(text) + "'";
  // from_chars rounds correctly to nearest but does not take a leading '+'.
  const std::string_view digits = text.starts_with('+') ? text.substr(1) : text;
  double value = 0;
  const char* end = digits.data() + digits.size();
  const auto [stop, error] = std::from_chars(digits.data(), end, value);
  if (error == std::errc::result_out_of_range) return {std::nullopt, quoted + " is out of the range of a double"};
  const bool two_signs = digits.size() < text.size() && digits.starts_with('-');
  if (error != std::errc{} || stop != end || digits.empty() || two_signs)
    return {std::nullopt, quoted + " is not a number"};
  if (!std::isfinite(value)) return {std::nullopt, quoted + " is not finite (NaN or infinity)"};
  return {value, {}};
}

}  // namespace replan
