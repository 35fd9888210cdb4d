#include "experiments/report/report_format.h"

#include <cmath>
#include <cstdio>

namespace replan::experiments {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string percent_text(double percent) {
  std::string text = fixed(percent, 1);
  if (text.ends_with(".0")) text.resize(text.size() - 2);
  return text;
}

std::string count_text(double count) { return fixed(std::round(count), 0); }

std::string p_value_text(double p) {
  if (p < 0.001) return "<0.001";
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", p);
  return text;
}

}  // namespace replan::experiments
