// `replan report DIR`: DIR/summary.csv, DIR/summary.md and DIR/tables/SCENARIO.tex from
// DIR/runs.csv; when DIR/thesis-conditions holds runs too, its own report and both side by
// side (conditions_comparison.h).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace replan::experiments {

struct ReportOptions {
  std::filesystem::path folder;
  std::optional<std::string> reference;  // the planner the others are tested against
  // data/reference/: the thesis's numbers, put beside ours in summary.md when present.
  std::filesystem::path thesis_reference;
};

// Throws std::runtime_error for a runs.csv that does not read.
void write_report(const ReportOptions& options);

}  // namespace replan::experiments
