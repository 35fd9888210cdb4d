// summary.md: a table per scenario of the summary, and where a scenario reproduces one of
// the thesis's settings, the thesis's numbers beside ours with the ratio ours / thesis.
#pragma once

#include <filesystem>

#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"

namespace replan::experiments {

// `runs_file` is named in the heading; `thesis` may be null (no reference numbers).
void write_summary_markdown(const Summary& summary, const ThesisReference* thesis,
                            const std::filesystem::path& runs_file, const std::filesystem::path& file);

}  // namespace replan::experiments
