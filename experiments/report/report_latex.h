// The LaTeX table of a scenario (booktabs), in the thesis's columns and then ours, for a
// paper to \input.
#pragma once

#include <filesystem>
#include <string>

#include "experiments/report/report_summary.h"

namespace replan::experiments {

// Text set as it reads: LaTeX's special characters escaped.
std::string latex_escape(const std::string& text);

// The table's file name for a scenario: its name with characters other than letters,
// digits, '-', '_' and '.' replaced by '_', and ".tex".
std::string latex_table_name(const std::string& scenario);

void write_latex_table(const Summary& summary, const std::string& scenario, const std::filesystem::path& file);

}  // namespace replan::experiments
