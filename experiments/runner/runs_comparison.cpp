#include "experiments/runner/runs_comparison.h"

#include <algorithm>
#include <map>
#include <ostream>

#include "experiments/runner/column_dictionary.h"

namespace replan::experiments {
namespace {

std::map<RunKey, const RunRow*> by_key(const std::vector<RunRow>& rows) {
  std::map<RunKey, const RunRow*> keyed;
  for (const RunRow& row : rows) keyed.emplace(row.key(), &row);
  return keyed;
}

std::string key_text(const RunKey& key) {
  return key.scenario + " / " + key.planner + " / run " + std::to_string(key.run);
}

}  // namespace

RunsComparison compare_runs(const std::vector<RunRow>& before, const std::vector<RunRow>& after) {
  RunsComparison comparison;
  comparison.before_rows = before.size();
  comparison.after_rows = after.size();
  const std::vector<std::string>& columns = runs_file_columns();
  std::vector<bool> compared(columns.size(), true);
  for (const ColumnEntry& entry : runs_file_dictionary()) {
    if (!entry.varies_by_machine) continue;
    compared[runs_file_column(entry.name)] = false;
    comparison.ignored_columns.push_back(entry.name);
  }
  const auto before_by_key = by_key(before), after_by_key = by_key(after);
  for (const auto& [key, row] : before_by_key) {
    const auto other = after_by_key.find(key);
    if (other == after_by_key.end()) {
      comparison.only_before.push_back(key);
      continue;
    }
    RowDifference difference{key, {}};
    for (std::size_t column = 0; column < columns.size(); ++column) {
      if (compared[column] && row->values[column] != other->second->values[column]) {
        difference.columns.push_back({columns[column], row->values[column], other->second->values[column]});
      }
    }
    if (!difference.columns.empty()) comparison.differing.push_back(std::move(difference));
  }
  for (const auto& [key, row] : after_by_key) {
    if (!before_by_key.contains(key)) comparison.only_after.push_back(key);
  }
  return comparison;
}

void write_runs_comparison(const RunsComparison& comparison, std::size_t rows_shown, std::ostream& out) {
  const std::size_t common = comparison.before_rows - comparison.only_before.size();
  out << "before " << comparison.before_rows << " rows, after " << comparison.after_rows << ", in both " << common
      << ", differing " << comparison.differing.size() << " (every column but";
  for (const std::string& column : comparison.ignored_columns) {
    out << (&column == &comparison.ignored_columns.front() ? " " : ", ") << column;
  }
  out << ")\n";
  std::vector<std::string> lines;
  for (const RunKey& key : comparison.only_before) lines.push_back("only before: " + key_text(key));
  for (const RunKey& key : comparison.only_after) lines.push_back("only after: " + key_text(key));
  for (const RowDifference& difference : comparison.differing) {
    std::string line = key_text(difference.key) + ":";
    for (const ColumnDifference& column : difference.columns) {
      line += " " + column.column + " '" + column.before + "' -> '" + column.after + "';";
    }
    lines.push_back(std::move(line));
  }
  for (std::size_t i = 0; i < std::min(lines.size(), rows_shown); ++i) out << "  " << lines[i] << '\n';
  if (lines.size() > rows_shown) out << "  and " << lines.size() - rows_shown << " more\n";
}

}  // namespace replan::experiments
