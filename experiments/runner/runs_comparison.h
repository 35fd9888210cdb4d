// Whether two runs.csv hold the same runs, value for value, the columns measured on the
// machine aside (the data dictionary's `varies_by_machine`: CPU seconds, peak memory). A
// run is fixed by its seed, so this is the check that a refactoring or a speed-up kept
// behaviour, and that a reproduction on another machine gave the thesis's runs again.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {

struct ColumnDifference {
  std::string column;
  std::string before, after;
};

struct RowDifference {
  RunKey key;
  std::vector<ColumnDifference> columns;  // in the file's column order
};

struct RunsComparison {
  std::size_t before_rows = 0, after_rows = 0;
  std::vector<RunKey> only_before, only_after;  // by key
  std::vector<RowDifference> differing;         // by key, rows in both that differ
  std::vector<std::string> ignored_columns;

  bool identical() const { return only_before.empty() && only_after.empty() && differing.empty(); }
};

RunsComparison compare_runs(const std::vector<RunRow>& before, const std::vector<RunRow>& after);

// A line of counts, then up to `rows_shown` of the runs in one file only and of the
// differing runs, each with the columns that differ.
void write_runs_comparison(const RunsComparison& comparison, std::size_t rows_shown, std::ostream& out);

}  // namespace replan::experiments
