#include "geometry/base/csv.h"

namespace replan {

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    const std::string& field = fields[i];
    const bool quoted = field.find_first_of(",\"") != std::string::npos;
    if (quoted) line += '"';
    for (const char c : field) {
      if (c == '"') line += '"';
      line += (c == '\n' || c == '\r') ? ' ' : c;
    }
    if (quoted) line += '"';
  }
  return line + '\n';
}

std::optional<std::vector<std::string>> split_csv_line(std::string_view line) {
  std::vector<std::string> fields(1);
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ',') {
      fields.emplace_back();
      ++i;
    } else if (c == '"' && fields.back().empty()) {
      // A quoted field runs to the quote that is not doubled.
      ++i;
      for (;;) {
        if (i >= line.size()) return std::nullopt;
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            fields.back() += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        fields.back() += line[i++];
      }
      if (i < line.size() && line[i] != ',') return std::nullopt;
    } else {
      fields.back() += c;
      ++i;
    }
  }
  return fields;
}

}  // namespace replan
