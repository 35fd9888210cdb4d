// The inverse of run_record_values(): a row of text read from a file (a header's column
// names and one line's values) back into a RunRecord, refusing whatever run_record_values()
// could not have written. Columns are found by name, so their order is the file's.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/sim/run_record.h"

namespace replan::experiments {

// One row as a file holds it, and where: its errors name the file, line and column.
struct RowText {
  const std::vector<std::string>& columns;
  const std::vector<std::string>& values;  // one per column
  std::string file;
  std::size_t line = 0;

  // The value in the named column; a FileError when the row has no such column.
  const std::string& value(std::string_view column) const;
  [[noreturn]] void refuse(std::string_view column, const std::string& problem) const;
};

// Which columns hold values: every one, or (the row of a run that failed before it
// measured anything) the key and the seed, every measurement empty.
enum class RecordPart { whole, key_and_seed };

// Throws FileError("FILE", LINE, "column NAME: problem") on a missing column, a value that
// is not of its column's kind (junk, NaN, infinity, a negative or fractional count), a
// measurement of a key-only row, or a successful run without a time to goal.
RunRecord parse_run_record(const RowText& row, RecordPart part = RecordPart::whole);

}  // namespace replan::experiments
