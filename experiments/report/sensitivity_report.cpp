#include "experiments/report/sensitivity_report.h"

#include <fstream>
#include <stdexcept>

#include "experiments/report/claims_reader.h"
#include "experiments/report/external_program.h"
#include "experiments/report/report_latex.h"
#include "experiments/report/sensitivity_figures.h"
#include "experiments/report/sensitivity_table.h"
#include "experiments/report/sensitivity_writers.h"

namespace replan::experiments {

namespace fs = std::filesystem;

namespace {

// "" for the paper's own folder, "-thesis-conditions" for "thesis-conditions/".
std::string paper_label_suffix(std::string folder) {
  while (!folder.empty() && folder.back() == '/') folder.pop_back();
  return folder.empty() ? folder : "-" + fs::path(latex_table_name(folder)).stem().string();
}

}  // namespace

std::vector<ClaimAlongSweep> sensitivity_claims(const std::vector<RunResult>& runs, const fs::path& thesis_reference) {
  const fs::path claims_file = thesis_reference / "claims.toml";
  if (thesis_reference.empty() || !fs::exists(claims_file)) return {};
  const std::vector<Claim> claims = read_claims(claims_file);
  std::vector<ClaimAlongSweep> along;
  for (const SensitivitySweep& sweep : sensitivity_sweeps(runs)) {
    for (ClaimAlongSweep& claim : claims_along_sweep(claims, sweep)) along.push_back(std::move(claim));
  }
  return along;
}

SensitivityOutcome write_sensitivity(const SensitivityOptions& options) {
  require_program("gnuplot", "gnuplot-nox");
  const fs::path runs_file = options.folder / "runs.csv";
  const std::vector<RunResult> runs = read_run_results(runs_file);
  const std::vector<SensitivitySweep> sweeps = sensitivity_sweeps(runs);
  if (sweeps.empty()) {
    throw std::runtime_error(runs_file.string() +
                             ": no sensitivity runs (scenarios named SETTING@KEY-VALUE, as "
                             "data/experiments/sensitivity.toml's are)");
  }
  const fs::path out = options.folder / "sensitivity";
  fs::create_directories(out);
  const std::vector<SensitivityRow> rows = sensitivity_rows(sweeps);
  write_sensitivity_csv(rows, out / "sensitivity.csv");
  const std::vector<ClaimAlongSweep> claims = sensitivity_claims(runs, options.thesis_reference);
  SensitivityOutcome outcome{sweeps.size(), {}};
  for (const ClaimAlongSweep& claim : claims) {
    for (VerdictFlip& flip : verdict_flips(claim)) outcome.flips.push_back(std::move(flip));
  }
  write_verdicts_csv(claims, out / "verdicts.csv");
  write_flips_csv(outcome.flips, out / "flips.csv");
  const std::string label_suffix = paper_label_suffix(options.paper_folder);
  write_flips_latex(claims, out / "flips.tex", "table:flips" + label_suffix);
  {
    std::ofstream markdown(out / "sensitivity.md", std::ios::binary);
    write_sensitivity_markdown(claims, markdown);
    if (!markdown.flush()) throw std::runtime_error((out / "sensitivity.md").string() + ": cannot be written");
  }
  write_column_dictionary(
      out, {{"sensitivity.csv", "One row per (key, value, setting, planner), written by `replan sensitivity`.",
             &sensitivity_file_dictionary()},
            {"verdicts.csv", "One row per (claim, key, value): the claim decided on that value's runs alone.",
             &verdicts_file_dictionary()},
            {"flips.csv", "One row per change of a claim's verdict between neighbouring values of a key.",
             &flips_file_dictionary()}});
  write_sensitivity_figures(rows, options.plots, out / "figures", {options.paper_folder, label_suffix});
  return outcome;
}

}  // namespace replan::experiments
