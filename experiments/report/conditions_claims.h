// Every claim's verdict under both conditions, from the same claims file decided once on
// today's runs and once on the runs under the thesis's conditions: conditions/claims.csv,
// conditions/claims.tex and a part of summary.md's section on the two presets.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "experiments/report/claims_evaluation.h"
#include "experiments/runner/column_dictionary.h"

namespace replan::experiments {

struct ConditionsVerdicts {
  std::vector<ClaimResult> today;
  std::vector<ClaimResult> thesis_conditions;  // the same claims, in the same order
};

const std::vector<ColumnEntry>& conditions_claims_file_dictionary();
inline constexpr const char* conditions_claims_file_description =
    "One row per claim of the thesis (data/reference/claims.toml) with its verdict under today's conditions and "
    "under the thesis's, written by `replan report` when DIR/thesis-conditions holds runs.";

// Throws std::invalid_argument when the two lists are not the same claims.
void write_conditions_claims_csv(const ConditionsVerdicts& verdicts, const std::filesystem::path& file);
void write_conditions_claims_latex(const ConditionsVerdicts& verdicts, const std::filesystem::path& file);
void write_conditions_claims_markdown(const ConditionsVerdicts& verdicts, std::ostream& out);

}  // namespace replan::experiments
