// The thesis's five tables under both conditions: per setting and planner, one line of the
// thesis's own numbers, one of ours under today's conditions and one of ours under the
// thesis's (experiments/scenario/conditions.h), so a reader sees at once which of the
// thesis's numbers each preset comes near.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"

namespace replan::experiments {

struct ConditionsSummaries {
  const Summary& today;
  const Summary& thesis_conditions;
  const ThesisReference* thesis;  // null: no reference numbers
};

// The scenarios both summaries have, in today's order.
std::vector<std::string> shared_scenarios(const ConditionsSummaries& summaries);

// One table (booktabs), labelled table:conditions-SCENARIO.
void write_conditions_table_latex(const ConditionsSummaries& summaries, const std::string& scenario,
                                  const std::filesystem::path& file);
// The same for every shared scenario, a heading each, for summary.md.
void write_conditions_tables_markdown(const ConditionsSummaries& summaries, std::ostream& out);

}  // namespace replan::experiments
