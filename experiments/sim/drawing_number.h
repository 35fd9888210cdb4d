// Coordinates as pictures and replays write them: a hundredth of a map unit is far below
// a pixel, and the shorter text keeps a replay of thousands of ticks small.
#pragma once

#include <string>

namespace replan::experiments {

// Fixed-point with two decimals, trailing zeros dropped: "50", "12.35", "0.1".
std::string drawing_number(double value);

}  // namespace replan::experiments
