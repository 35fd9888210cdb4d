#include "experiments/report/conditions_comparison.h"

#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "experiments/report/claims_reader.h"
#include "experiments/report/conditions_claims.h"
#include "experiments/report/conditions_tables.h"
#include "experiments/report/report_latex.h"
#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {

namespace fs = std::filesystem;

fs::path thesis_conditions_folder(const fs::path& folder) { return folder / "thesis-conditions"; }

bool has_thesis_conditions(const fs::path& folder) { return fs::exists(thesis_conditions_folder(folder) / "runs.csv"); }

void write_conditions_comparison(const fs::path& folder, const fs::path& thesis_reference) {
  const std::vector<RunResult> today_runs = read_run_results(folder / "runs.csv");
  const std::vector<RunResult> preset_runs = read_run_results(thesis_conditions_folder(folder) / "runs.csv");
  const Summary today = summarize(today_runs, std::nullopt);
  const Summary preset = summarize(preset_runs, std::nullopt);
  std::optional<ThesisReference> thesis;
  if (!thesis_reference.empty() && fs::exists(thesis_reference / "thesis.csv")) thesis.emplace(thesis_reference);
  const ConditionsSummaries summaries{today, preset, thesis ? &*thesis : nullptr};

  const fs::path out = folder / "conditions";
  fs::create_directories(out);
  for (const std::string& scenario : shared_scenarios(summaries)) {
    write_conditions_table_latex(summaries, scenario, out / latex_table_name(scenario));
  }
  std::optional<ConditionsVerdicts> verdicts;
  const fs::path claims_file = thesis_reference / "claims.toml";
  if (!thesis_reference.empty() && fs::exists(claims_file)) {
    const std::vector<Claim> claims = read_claims(claims_file);
    verdicts = ConditionsVerdicts{evaluate_claims(claims, today_runs), evaluate_claims(claims, preset_runs)};
    write_conditions_claims_csv(*verdicts, out / "claims.csv");
    write_conditions_claims_latex(*verdicts, out / "claims.tex");
  }

  std::ofstream markdown(folder / "summary.md", std::ios::binary | std::ios::app);
  markdown << "\n## Under today's conditions and the thesis's\n\n"
              "This folder's runs are under today's conditions; thesis-conditions/ holds the same experiments under "
              "the thesis's (the fitted cost of its machine's checks and "
              "look-ups against a budget that binds, and its robot speed), with its own report. Below, every "
              "claim's verdict under each, then per setting the thesis's numbers, ours today and ours under its "
              "conditions.\n";
  if (verdicts) write_conditions_claims_markdown(*verdicts, markdown);
  write_conditions_tables_markdown(summaries, markdown);
  if (!markdown.flush()) throw std::runtime_error((folder / "summary.md").string() + ": cannot be written");
}

}  // namespace replan::experiments
