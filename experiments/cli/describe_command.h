// `replan describe NAME`: a planner's summary, citation and every parameter with its
// default, range and reason; a misspelt name gets the closest one offered.
#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace replan::experiments {

// Throws std::invalid_argument for a name no planner has, naming the closest one.
void run_describe(const std::string& planner, std::ostream& out);

// Levenshtein distance: the fewest insertions, deletions and substitutions of single
// characters that turn one text into the other.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest `name` by edit distance (the first of equals), if it is near
// enough to be a misspelling: at most a third of the longer text's characters differ.
std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace replan::experiments
