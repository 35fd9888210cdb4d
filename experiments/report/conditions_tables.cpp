#include "experiments/report/conditions_tables.h"

#include <algorithm>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "experiments/report/report_format.h"
#include "experiments/report/report_latex.h"

namespace replan::experiments {
namespace {

// One line of a table: where its numbers come from and the numbers.
struct ConditionsLine {
  std::string source;
  std::optional<double> success_rate;
  std::optional<double> success_without_contact_rate;
  std::optional<double> collision_checks;
  std::optional<double> lookups;
  std::optional<double> time_mean;
  std::optional<double> time_std;
};

ConditionsLine ours(const std::string& source, const PlannerSummary& planner) {
  return {source,
          planner.success_rate(),
          planner.success_without_contact_rate(),
          planner.collision_checks_mean,
          planner.lookups_mean,
          planner.time_mean,
          planner.time_std};
}

// The planners of a scenario in either summary: the thesis's in its tables' order, then the
// others by name (each summary is sorted so).
std::vector<std::string> scenario_planners(const ConditionsSummaries& summaries,
                                           const std::optional<ThesisResults>& thesis, const std::string& scenario) {
  std::vector<std::string> ran;
  for (const Summary* summary : {&summaries.today, &summaries.thesis_conditions}) {
    for (const PlannerSummary& row : summary->planners) {
      if (row.scenario == scenario && std::ranges::find(ran, row.planner) == ran.end()) ran.push_back(row.planner);
    }
  }
  std::ranges::sort(ran);
  std::vector<std::string> planners;
  if (thesis) {
    for (const ThesisRow& row : thesis->rows) {
      if (std::ranges::find(ran, row.planner) != ran.end()) planners.push_back(row.planner);
    }
  }
  for (const std::string& planner : ran) {
    if (std::ranges::find(planners, planner) == planners.end()) planners.push_back(planner);
  }
  return planners;
}

// A planner's lines: the thesis's (when it has the planner), today's, the thesis's conditions'.
std::vector<ConditionsLine> planner_lines(const ConditionsSummaries& summaries,
                                          const std::optional<ThesisResults>& thesis, const std::string& scenario,
                                          const std::string& planner) {
  std::vector<ConditionsLine> lines;
  if (thesis) {
    for (const ThesisRow& row : thesis->rows) {
      if (row.planner != planner) continue;
      lines.push_back(
          {"thesis", row.success_rate, std::nullopt, row.collision_checks, row.lookups, row.time_mean, row.time_std});
    }
  }
  if (const PlannerSummary* today = find_summary(summaries.today, scenario, planner)) {
    lines.push_back(ours("today", *today));
  }
  if (const PlannerSummary* preset = find_summary(summaries.thesis_conditions, scenario, planner)) {
    lines.push_back(ours("thesis's conditions", *preset));
  }
  return lines;
}

std::optional<ThesisResults> thesis_results(const ConditionsSummaries& summaries, const std::string& scenario) {
  return summaries.thesis ? summaries.thesis->for_scenario(scenario) : std::nullopt;
}

std::string cell(const std::optional<double>& value, std::string (*format)(double), const std::string& none) {
  return value ? format(*value) : none;
}

std::string seconds(double value) { return fixed(value, 2); }

}  // namespace

std::vector<std::string> shared_scenarios(const ConditionsSummaries& summaries) {
  std::vector<std::string> scenarios;
  for (const PlannerSummary& row : summaries.today.planners) {
    if (!scenarios.empty() && scenarios.back() == row.scenario) continue;
    const bool in_both = std::ranges::any_of(summaries.thesis_conditions.planners, [&](const PlannerSummary& other) {
      return other.scenario == row.scenario;
    });
    if (in_both) scenarios.push_back(row.scenario);
  }
  return scenarios;
}

void write_conditions_table_latex(const ConditionsSummaries& summaries, const std::string& scenario,
                                  const std::filesystem::path& file) {
  const std::optional<ThesisResults> thesis = thesis_results(summaries, scenario);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  const std::string stem = std::filesystem::path(latex_table_name(scenario)).stem().string();
  out << "% Written by replan report from runs.csv and thesis-conditions/runs.csv; needs \\usepackage{booktabs}.\n"
         "\\begin{table}[htbp]\n\\centering\n\\caption{\\texttt{"
      << latex_escape(scenario) << "} under both conditions: "
      << (thesis ? "the thesis's numbers (" + latex_escape(thesis->source) +
                       (thesis->approximate ? ", approximate" : "") + "), "
                 : std::string())
      << "ours under today's conditions and ours under the thesis's. Time to goal over the successful runs (mean "
         "$\\pm$ standard deviation); S.R.\\ w/o c.: success without contact, which the thesis does not give.}\n"
      << "\\label{table:conditions-" << stem << "}\n"
      << "\\begin{tabular}{llrrrrr@{\\,$\\pm$\\,}l}\n\\toprule\n"
      << "Algorithm & Numbers & S.R.[\\%] & S.R.\\ w/o c.[\\%] & C.C. & N.N. & \\multicolumn{2}{c}{Time[s]} \\\\\n"
      << "\\midrule\n";
  bool first = true;
  for (const std::string& planner : scenario_planners(summaries, thesis, scenario)) {
    if (!first) out << "\\addlinespace\n";
    first = false;
    bool named = false;
    for (const ConditionsLine& line : planner_lines(summaries, thesis, scenario, planner)) {
      out << (named ? std::string() : latex_escape(planner)) << " & " << line.source << " & "
          << cell(line.success_rate, percent_text, "--") << " & "
          << cell(line.success_without_contact_rate, percent_text, "--") << " & "
          << cell(line.collision_checks, count_text, "--") << " & " << cell(line.lookups, count_text, "--") << " & "
          << cell(line.time_mean, seconds, "--") << " & " << cell(line.time_std, seconds, "--") << " \\\\\n";
      named = true;
    }
  }
  out << "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

void write_conditions_tables_markdown(const ConditionsSummaries& summaries, std::ostream& out) {
  for (const std::string& scenario : shared_scenarios(summaries)) {
    const std::optional<ThesisResults> thesis = thesis_results(summaries, scenario);
    out << "\n### " << scenario << "\n\n";
    if (thesis) out << "The thesis's numbers are its " << thesis->source << ".\n\n";
    out << "| Planner | Numbers | S.R. % | S.R. w/o contact % | C.C. | N.N. | Time [s] |\n"
           "|:--|:--|--:|--:|--:|--:|--:|\n";
    for (const std::string& planner : scenario_planners(summaries, thesis, scenario)) {
      for (const ConditionsLine& line : planner_lines(summaries, thesis, scenario, planner)) {
        std::string time = cell(line.time_mean, seconds, "—");
        if (line.time_std) time += " ± " + seconds(*line.time_std);
        out << "| " << planner << " | " << line.source << " | " << cell(line.success_rate, percent_text, "—") << " | "
            << cell(line.success_without_contact_rate, percent_text, "—") << " | "
            << cell(line.collision_checks, count_text, "—") << " | " << cell(line.lookups, count_text, "—") << " | "
            << time << " |\n";
      }
    }
  }
}

}  // namespace replan::experiments
