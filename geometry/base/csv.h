// CSV lines as replan writes and reads them (RFC 4180 quoting): a field holding a comma or
// a double quote is quoted, with quotes doubled. Fields never hold line breaks, so a
// line is a row and a half-written row is a line without its end.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace replan {

// The fields joined by commas, ended by '\n'. Line breaks in a field become spaces.
std::string csv_line(const std::vector<std::string>& fields);

// The fields of one line (without its '\n'); nullopt for a malformed line (an unclosed
// quote, text after a closing quote).
std::optional<std::vector<std::string>> split_csv_line(std::string_view line);

}  // namespace replan
