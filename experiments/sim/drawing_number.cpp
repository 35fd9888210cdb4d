#include "experiments/sim/drawing_number.h"

#include <array>
#include <charconv>
#include <limits>

namespace replan::experiments {

std::string drawing_number(double value) {
  std::array<char, std::numeric_limits<double>::max_exponent10 + 8> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed, 2).ptr;
  std::string text(buffer.data(), end);
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text == "-0" ? "0" : text;
}

}  // namespace replan::experiments
