#include "experiments/report/report_thesis.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "geometry/base/csv.h"
#include "geometry/base/parse_decimal.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

// Which scenario reproduces which of the thesis's tables (chapter 4).
struct ThesisTable {
  std::string_view scenario;
  std::string_view setting;  // as thesis.csv names it
  int map;
  std::string_view source;
};
constexpr std::array thesis_tables{
    ThesisTable{"dynamic-map1", "dynamic", 1, "table 4.1 (dynamic environment, map 1)"},
    ThesisTable{"dynamic-map2", "dynamic", 2, "table 4.2 (dynamic environment, map 2)"},
    ThesisTable{"partially-known-map1", "partially-known", 1, "table 4.3 (partially known environment, map 1)"},
    ThesisTable{"partially-known-map2", "partially-known", 2, "table 4.4 (partially known environment, map 2)"},
    ThesisTable{"unknown-map1", "unknown", 1, "table 4.5 (unknown environment, map 1)"},
};
// The sweep's scenarios are this followed by the number of moving obstacles.
constexpr std::string_view sweep_prefix = "sweep-moving-map1-";

struct PlannerName {
  std::string_view thesis;
  std::string_view ours;
};
constexpr std::array planner_names{
    PlannerName{"Multi-stage", "multistage"},   PlannerName{"RRT-EP/N", "rrt-epn"},
    PlannerName{"DRRT-noadv", "drrt-noadv"},    PlannerName{"DRRT-adv", "drrt-adv"},
    PlannerName{"MP-RRT-noadv", "mprrt-noadv"}, PlannerName{"MP-RRT-adv", "mprrt-adv"},
};

// A CSV file with a header, read by column name.
class ReferenceTable {
 public:
  explicit ReferenceTable(fs::path file) : file_(std::move(file)) {
    std::ifstream in(file_);
    if (!in) throw std::runtime_error(file_.string() + ": cannot be read");
    std::string line;
    while (std::getline(in, line)) {
      ++line_count_;
      std::optional<std::vector<std::string>> fields = split_csv_line(line);
      if (!fields) fail(line_count_, "malformed CSV");
      if (line_count_ == 1) {
        for (std::size_t i = 0; i < fields->size(); ++i) columns_[(*fields)[i]] = i;
      } else if (fields->size() != columns_.size()) {
        fail(line_count_, "has " + std::to_string(fields->size()) + " fields, not " + std::to_string(columns_.size()));
      } else {
        rows_.push_back(std::move(*fields));
      }
    }
  }

  std::size_t size() const { return rows_.size(); }

  const std::string& text(std::size_t row, const std::string& column) const {
    const auto found = columns_.find(column);
    if (found == columns_.end()) fail(1, "has no column " + column);
    return rows_[row][found->second];
  }

  std::optional<double> number(std::size_t row, const std::string& column) const {
    const std::string& value = text(row, column);
    if (value.empty()) return std::nullopt;
    const ParsedDecimal parsed = parse_finite_decimal(value);
    if (!parsed.value) fail(row + 2, column + ": " + parsed.problem);
    return parsed.value;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
    throw std::runtime_error(file_.string() + ":" + std::to_string(line) + ": " + problem);
  }

  fs::path file_;
  std::size_t line_count_ = 0;
  std::map<std::string, std::size_t> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace

std::optional<std::string> planner_for_thesis_name(std::string_view thesis_planner) {
  const auto found = std::ranges::find(planner_names, thesis_planner, &PlannerName::thesis);
  if (found == planner_names.end()) return std::nullopt;
  return std::string(found->ours);
}

bool is_thesis_planner(std::string_view planner) {
  return std::ranges::find(planner_names, planner, &PlannerName::ours) != planner_names.end();
}

ThesisReference::ThesisReference(const fs::path& folder) {
  const auto read = [this](const fs::path& file, bool sweep) {
    const ReferenceTable table(file);
    for (std::size_t i = 0; i < table.size(); ++i) {
      Entry entry;
      entry.setting = table.text(i, "setting");
      entry.map = static_cast<int>(table.number(i, "map").value_or(0));
      if (sweep) entry.moving_obstacles = static_cast<int>(table.number(i, "moving_obstacles").value_or(0));
      ThesisRow& row = entry.row;
      row.thesis_planner = table.text(i, "planner");
      row.planner = planner_for_thesis_name(row.thesis_planner).value_or(row.thesis_planner);
      row.success_rate = table.number(i, "success_rate");
      row.time_mean = table.number(i, "time_mean");
      if (!sweep) {
        row.collision_checks = table.number(i, "collision_checks");
        row.lookups = table.number(i, "lookups");
        row.time_std = table.number(i, "time_std");
      }
      entries_.push_back(std::move(entry));
    }
  };
  read(folder / "thesis.csv", false);
  read(folder / "thesis-sweep.csv", true);
}

std::optional<ThesisResults> ThesisReference::for_scenario(const std::string& scenario) const {
  std::string setting;
  int map = 0;
  std::optional<int> moving_obstacles;
  ThesisResults results;
  if (const auto table = std::ranges::find(thesis_tables, scenario, &ThesisTable::scenario);
      table != thesis_tables.end()) {
    setting = table->setting;
    map = table->map;
    results.source = table->source;
  } else if (scenario.starts_with(sweep_prefix)) {
    const std::string count = scenario.substr(sweep_prefix.size());
    if (count.empty() || !std::ranges::all_of(count, [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
    setting = "dynamic";
    map = 1;
    moving_obstacles = std::stoi(count);
    results.source = "figures 4.6 and 4.7 (times.png, success-rate.png) at " + count + " moving obstacles, map 1";
    results.approximate = true;
  } else {
    return std::nullopt;
  }
  for (const Entry& entry : entries_) {
    if (entry.setting == setting && entry.map == map && entry.moving_obstacles == moving_obstacles) {
      results.rows.push_back(entry.row);
    }
  }
  if (results.rows.empty()) return std::nullopt;
  results.map = map;
  return results;
}

}  // namespace replan::experiments
