#include "experiments/report/report.h"

#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "experiments/report/report_latex.h"
#include "experiments/report/report_markdown.h"
#include "experiments/report/report_rankings.h"
#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {

void write_report(const ReportOptions& options) {
  namespace fs = std::filesystem;
  const fs::path runs_file = options.folder / "runs.csv";
  const Summary summary = summarize(read_run_results(runs_file), options.reference);
  write_summary_csv(summary, options.folder / "summary.csv");

  std::optional<ThesisReference> thesis;
  if (!options.thesis_reference.empty() && fs::exists(options.thesis_reference / "thesis.csv")) {
    thesis.emplace(options.thesis_reference);
  }
  write_summary_markdown(summary, thesis ? &*thesis : nullptr, runs_file, options.folder / "summary.md");
  const std::vector<RankingComparison> rankings =
      thesis ? compare_rankings(summary, *thesis) : std::vector<RankingComparison>{};
  if (thesis) {
    std::ofstream markdown(options.folder / "summary.md", std::ios::binary | std::ios::app);
    write_rankings_markdown(rankings, markdown);
    if (!markdown.flush()) throw std::runtime_error((options.folder / "summary.md").string() + ": cannot be written");
  }
  write_rankings_latex(rankings, options.folder / "rankings.tex");

  const fs::path tables = options.folder / "tables";
  fs::create_directories(tables);
  std::string scenario;
  for (const PlannerSummary& planner : summary.planners) {
    if (planner.scenario == scenario) continue;
    scenario = planner.scenario;
    write_latex_table(summary, scenario, tables / latex_table_name(scenario));
  }
}

}  // namespace replan::experiments
