// Doubles as the shortest text that reads back to the same value, for CSV and JSON.
#pragma once

#include <string>

namespace replan {

std::string number_text(double value);

}  // namespace replan
