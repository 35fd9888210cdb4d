#include "experiments/report/report.h"

#include <algorithm>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "experiments/report/claims_evaluation.h"
#include "experiments/report/claims_reader.h"
#include "experiments/report/claims_writers.h"
#include "experiments/report/conditions_claims.h"
#include "experiments/report/conditions_comparison.h"
#include "experiments/report/report_latex.h"
#include "experiments/report/report_markdown.h"
#include "experiments/report/report_rankings.h"
#include "experiments/report/report_standings.h"
#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"
#include "experiments/report/sensitivity_report.h"
#include "experiments/report/sensitivity_writers.h"
#include "experiments/report/thesis_cost_fit.h"
#include "experiments/runner/column_dictionary.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {
namespace {

// summary.csv, in its column order (report_summary.cpp writes it).
const std::vector<ColumnEntry>& summary_file_dictionary() {
  static const std::vector<ColumnEntry> columns{
      {"scenario", "", "the scenario's name"},
      {"planner", "", "the planner's name"},
      {"runs", "count", "runs with status ok; the rates and means below are over them"},
      {"errors", "count", "runs that threw, crashed or timed out (not in the statistics)"},
      {"success_rate", "percent (0 to 100)", "share of the runs that reached the goal (the thesis's S.R.)"},
      {"collision_checks_mean", "count", "mean collision checks over every run (the thesis's C.C.)"},
      {"lookups_mean", "count", "mean nearest-neighbour look-ups over every run (the thesis's N.N.)"},
      {"time_mean", "simulated seconds", "mean time to goal over the successful runs, as the thesis's"},
      {"time_std", "simulated seconds", "sample standard deviation (divisor n - 1) of those times; needs two"},
      {"time_median", "simulated seconds", "median of those times"},
      {"time_ci_low", "simulated seconds", "lower end of the 95 % percentile bootstrap interval of time_mean"},
      {"time_ci_high", "simulated seconds", "upper end of that interval"},
      {"success_without_contact_rate", "percent (0 to 100)", "share of the runs that reached the goal untouched"},
      {"reference", "", "the planner this row's times are tested against, when they are"},
      {"reference_pairs", "count", "runs (same index) that both this planner and the reference finished"},
      {"wilcoxon_z", "standard normal", "Wilcoxon signed-rank statistic of the paired times, normal approximation"},
      {"wilcoxon_p", "probability", "its two-sided p-value"},
  };
  return columns;
}

// Whether any claim has data: today's claims are left out of a report their planners did not run in.
bool any_with_data(const std::vector<ClaimResult>& claims) {
  return std::ranges::any_of(claims,
                             [](const ClaimResult& claim) { return claim.verdict != ClaimResult::Verdict::no_data; });
}

// Claims decided on the runs: STEM.csv, a section of summary.md and STEM.tex.
void write_claims(const std::vector<ClaimResult>& claims, const ClaimsSection& section, const std::string& stem,
                  const std::filesystem::path& folder) {
  write_claims_csv(claims, folder / (stem + ".csv"));
  std::ofstream markdown(folder / "summary.md", std::ios::binary | std::ios::app);
  write_claims_markdown(claims, section, markdown);
  if (!markdown.flush()) throw std::runtime_error((folder / "summary.md").string() + ": cannot be written");
  write_claims_latex(claims, section, folder / (stem + ".tex"));
}

}  // namespace

void write_report(const ReportOptions& options) {
  namespace fs = std::filesystem;
  const fs::path runs_file = options.folder / "runs.csv";
  const std::vector<RunResult> runs = read_run_results(runs_file);
  const Summary summary = summarize(runs, options.reference);
  write_summary_csv(summary, options.folder / "summary.csv");
  const fs::path claims_file = options.thesis_reference / "claims.toml";
  const bool with_claims = !options.thesis_reference.empty() && fs::exists(claims_file);
  std::vector<DictionarySection> dictionary{
      {"runs.csv", runs_file_description, &runs_file_dictionary()},
      {"summary.csv", "One row per (scenario, planner), written by `replan report`.", &summary_file_dictionary()}};
  if (with_claims) dictionary.push_back({"claims.csv", claims_file_description, &claims_file_dictionary()});
  const bool with_thesis_conditions = has_thesis_conditions(options.folder);
  if (with_claims && with_thesis_conditions) {
    dictionary.push_back(
        {"conditions/claims.csv", conditions_claims_file_description, &conditions_claims_file_dictionary()});
  }
  const fs::path today_claims_file = options.thesis_reference / "today-claims.toml";
  std::vector<ClaimResult> today_claims;
  if (!options.thesis_reference.empty() && fs::exists(today_claims_file)) {
    today_claims = evaluate_claims(read_claims(today_claims_file), runs);
  }
  const bool with_today_claims = any_with_data(today_claims);
  if (with_today_claims) {
    dictionary.push_back({"today-claims.csv", today_claims_file_description, &claims_file_dictionary()});
  }
  CostFit cost_fit;
  if (!options.thesis_reference.empty() && fs::exists(options.thesis_reference / "thesis.csv")) {
    cost_fit = fit_thesis_costs(runs, ThesisReference(options.thesis_reference));
  }
  if (!cost_fit.rows.empty()) {
    dictionary.push_back({"thesis-cost-fit.csv", cost_fit_file_description, &cost_fit_file_dictionary()});
  }
  write_column_dictionary(options.folder, dictionary);

  std::optional<ThesisReference> thesis;
  if (!options.thesis_reference.empty() && fs::exists(options.thesis_reference / "thesis.csv")) {
    thesis.emplace(options.thesis_reference);
  }
  write_summary_markdown(summary, thesis ? &*thesis : nullptr, runs_file, options.folder / "summary.md");
  const std::vector<RankingComparison> rankings =
      thesis ? compare_rankings(summary, *thesis) : std::vector<RankingComparison>{};
  const std::vector<ScenarioStandings> standing = standings(summary);
  {
    std::ofstream markdown(options.folder / "summary.md", std::ios::binary | std::ios::app);
    if (thesis) write_rankings_markdown(rankings, markdown);
    write_standings_markdown(standing, markdown);
    if (!markdown.flush()) throw std::runtime_error((options.folder / "summary.md").string() + ": cannot be written");
  }
  if (!cost_fit.rows.empty()) {
    write_cost_fit(cost_fit, options.folder);
    write_cost_fit_latex(cost_fit, options.folder / "thesis-cost-fit.tex");
    std::ofstream markdown(options.folder / "summary.md", std::ios::binary | std::ios::app);
    write_cost_fit_summary(cost_fit, markdown);
    if (!markdown.flush()) throw std::runtime_error((options.folder / "summary.md").string() + ": cannot be written");
  }
  write_rankings_latex(rankings, options.folder / "rankings.tex");
  write_standings_latex(standing, options.folder / "standings.tex");
  if (with_claims) {
    write_claims(evaluate_claims(read_claims(claims_file), runs), thesis_claims_section(), "claims", options.folder);
  }
  if (with_today_claims) write_claims(today_claims, today_claims_section(), "today-claims", options.folder);
  if (const std::vector<ClaimAlongSweep> along = sensitivity_claims(runs, options.thesis_reference); !along.empty()) {
    std::ofstream markdown(options.folder / "summary.md", std::ios::binary | std::ios::app);
    write_sensitivity_markdown(along, markdown);
    if (!markdown.flush()) throw std::runtime_error((options.folder / "summary.md").string() + ": cannot be written");
  }

  const fs::path tables = options.folder / "tables";
  fs::create_directories(tables);
  std::string scenario;
  for (const PlannerSummary& planner : summary.planners) {
    if (planner.scenario == scenario) continue;
    scenario = planner.scenario;
    write_latex_table(summary, scenario, tables / latex_table_name(scenario));
  }

  if (with_thesis_conditions) {
    ReportOptions preset = options;
    preset.folder = thesis_conditions_folder(options.folder);
    write_report(preset);
    write_conditions_comparison(options.folder, options.thesis_reference);
  }
}

}  // namespace replan::experiments
