// A reproduction under both conditions: its folder DIR holds the runs under today's
// conditions, DIR/thesis-conditions those under the thesis's (experiments/scenario/conditions.h),
// each with its own report. From both, `replan report DIR` writes
//   DIR/conditions/SCENARIO.tex  the thesis's tables with both presets' numbers (conditions_tables.h)
//   DIR/conditions/claims.csv, claims.tex  every claim's verdict under each (conditions_claims.h)
// and a section of DIR/summary.md with both.
#pragma once

#include <filesystem>

namespace replan::experiments {

// DIR/thesis-conditions.
std::filesystem::path thesis_conditions_folder(const std::filesystem::path& folder);
// Whether DIR/thesis-conditions holds a runs.csv.
bool has_thesis_conditions(const std::filesystem::path& folder);

// `thesis_reference` is data/reference/ (its claims and numbers are used when present).
// Throws std::runtime_error for a runs.csv that does not read.
void write_conditions_comparison(const std::filesystem::path& folder, const std::filesystem::path& thesis_reference);

}  // namespace replan::experiments
