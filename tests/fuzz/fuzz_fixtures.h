// Small valid files that fuzzed inputs name or run against, written into fuzz_folder() under
// the names the seed corpora use.
#pragma once

#include <string_view>

namespace replan::fuzz {

// A map with both obstacle kinds and a robot half-size, so queries meet every kind of answer.
inline constexpr std::string_view map_name = "map.rmap";
inline constexpr std::string_view map_text =
    "replan-map 1\n"
    "bounds 20 10\n"
    "robot 0.5\n"
    "start 2.5 2.5\n"
    "goal 19 9\n"
    "rect 4 0 6 6\n"
    "hidden 10 4 12.25 10\n"
    "rect 14 2 16 3.5\n";

inline constexpr std::string_view positions_name = "positions.txt";
inline constexpr std::string_view positions_text = "8 8 0.5\n13 1 0.5\n";

inline constexpr std::string_view scenario_name = "scenario.toml";
inline constexpr std::string_view scenario_text =
    "map = \"map.rmap\"\n"
    "environment = \"dynamic\"\n"
    "[moving]\n"
    "count = 2\n"
    "positions = \"positions.txt\"\n";

}  // namespace replan::fuzz
