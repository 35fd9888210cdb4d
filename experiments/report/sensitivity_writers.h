// What `replan sensitivity` writes of the claims along its sweeps: verdicts.csv (each
// claim's verdict at each value), flips.csv (where it changes), flips.tex (the paper's
// table) and a section of markdown.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "experiments/report/sensitivity_flips.h"
#include "experiments/runner/column_dictionary.h"

namespace replan::experiments {

// verdicts.csv's and flips.csv's columns, in order, for COLUMNS.md.
const std::vector<ColumnEntry>& verdicts_file_dictionary();
const std::vector<ColumnEntry>& flips_file_dictionary();

void write_verdicts_csv(const std::vector<ClaimAlongSweep>& claims, const std::filesystem::path& file);
void write_flips_csv(const std::vector<VerdictFlip>& flips, const std::filesystem::path& file);
// One row per (claim, key): the verdicts, lowest value first, and the values between which
// they change; a longtable labelled `label`.
void write_flips_latex(const std::vector<ClaimAlongSweep>& claims, const std::filesystem::path& file,
                       const std::string& label);
// Per key: a table of the claims' verdicts at each value, and each claim's flips.
void write_sensitivity_markdown(const std::vector<ClaimAlongSweep>& claims, std::ostream& out);

}  // namespace replan::experiments
