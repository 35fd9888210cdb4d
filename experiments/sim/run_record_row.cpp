#include "experiments/sim/run_record_row.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <optional>

#include "geometry/base/file_error.h"
#include "geometry/base/parse_decimal.h"

namespace replan::experiments {
namespace {

// Reads the columns of one row, each by the kind run_record_values() writes it as.
class RecordReader {
 public:
  RecordReader(const RowText& row, RecordPart part) : row_(row), part_(part) {}

  std::string text(std::string_view column) const { return row_.value(column); }

  template <typename Count>
  Count count(std::string_view column) const {
    const std::string& text = row_.value(column);
    Count value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || text.front() == '-' || error != std::errc() || end != text.data() + text.size()) {
      row_.refuse(column, "'" + text + "' is not a whole number from 0 to " +
                              std::to_string(std::numeric_limits<Count>::max()));
    }
    return value;
  }

  // The measurements: in a key-only row they must be empty, and keep their defaults.
  template <typename Count>
  Count measured_count(std::string_view column) const {
    return key_only(column) ? 0 : count<Count>(column);
  }

  std::optional<std::uint64_t> optional_count(std::string_view column) const {
    if (key_only(column) || row_.value(column).empty()) return std::nullopt;
    return count<std::uint64_t>(column);
  }

  bool boolean(std::string_view column) const {
    if (key_only(column)) return false;
    const std::string& text = row_.value(column);
    if (text != "true" && text != "false") row_.refuse(column, "'" + text + "' is neither true nor false");
    return text == "true";
  }

  std::optional<double> optional_number(std::string_view column) const {
    if (key_only(column)) return std::nullopt;
    const std::string& text = row_.value(column);
    if (text.empty()) return std::nullopt;
    const ParsedDecimal parsed = parse_finite_decimal(text);
    if (!parsed.value) row_.refuse(column, parsed.problem);
    return parsed.value;
  }

  double number(std::string_view column) const {
    if (key_only(column)) return 0;
    const std::optional<double> value = optional_number(column);
    if (!value) row_.refuse(column, "is empty; it is always measured");
    return *value;
  }

 private:
  bool key_only(std::string_view column) const {
    if (part_ != RecordPart::key_and_seed) return false;
    if (!row_.value(column).empty()) row_.refuse(column, "holds a value, but the run failed before measuring");
    return true;
  }

  const RowText& row_;
  RecordPart part_;
};

}  // namespace

const std::string& RowText::value(std::string_view column) const {
  const auto found = std::ranges::find(columns, column);
  if (found == columns.end()) throw FileError(file, line, "column " + std::string(column) + " is missing");
  const auto index = static_cast<std::size_t>(found - columns.begin());
  if (index >= values.size()) throw FileError(file, line, "column " + std::string(column) + " is missing");
  return values[index];
}

void RowText::refuse(std::string_view column, const std::string& problem) const {
  throw FileError(file, line, "column " + std::string(column) + ": " + problem);
}

RunRecord parse_run_record(const RowText& row, RecordPart part) {
  const RecordReader read(row, part);
  RunRecord record;
  record.scenario = read.text("scenario");
  record.planner = read.text("planner");
  record.run = read.count<int>("run");
  record.seed = read.count<std::uint64_t>("seed");
  record.success = read.boolean("success");
  record.success_without_contact = read.boolean("success_without_contact");
  record.time_to_goal = read.optional_number("time_to_goal");
  if (record.success && !record.time_to_goal) row.refuse("time_to_goal", "is empty for a successful run");
  record.collision_checks = read.measured_count<std::uint64_t>("collision_checks");
  record.lookups = read.measured_count<std::uint64_t>("lookups");
  record.path_length = read.number("path_length");
  record.planning_cpu_seconds = read.number("planning_cpu_seconds");
  record.stalled_seconds = read.number("stalled_seconds");
  record.restarts = read.measured_count<std::uint64_t>("restarts");
  record.contacts = read.measured_count<std::uint64_t>("contacts");
  record.first_contact_time = read.optional_number("first_contact_time");
  record.min_clearance = read.optional_number("min_clearance");
  record.ticks = read.measured_count<std::uint64_t>("ticks");
  record.peak_rss_mib = read.optional_number("peak_rss_mib");
  record.cells_walked = read.optional_count("cells_walked");
  record.static_rectangles_tested = read.optional_count("static_rectangles_tested");
  record.moving_rectangles_tested = read.optional_count("moving_rectangles_tested");
  record.points_visited = read.optional_count("points_visited");
  return record;
}

}  // namespace replan::experiments
