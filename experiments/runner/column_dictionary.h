// COLUMNS.md, the data dictionary of an output folder: every column of runs.csv (and of
// summary.csv once reported), its unit and meaning, so the files explain themselves to
// whoever opens them in a spreadsheet or pandas without this program at hand.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace replan::experiments {

struct ColumnEntry {
  std::string name;
  std::string unit;  // "" when the column has none (names, flags, counts say so)
  std::string meaning;
  // Measured on the machine that ran (CPU time, memory), so no two machines agree on it.
  bool varies_by_machine = false;
};

// runs.csv, in its column order.
const std::vector<ColumnEntry>& runs_file_dictionary();
inline constexpr const char* runs_file_description =
    "One row per run, appended as runs finish (so in no particular order); a run is (scenario, planner, run).";

// A section per file: `## file`, then a table of the entries. Replaces COLUMNS.md in
// `folder`. Throws std::runtime_error naming the file when it cannot be written.
struct DictionarySection {
  std::string file;
  std::string description;
  const std::vector<ColumnEntry>* columns;
};
void write_column_dictionary(const std::filesystem::path& folder, const std::vector<DictionarySection>& sections);

}  // namespace replan::experiments
