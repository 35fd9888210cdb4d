// `replan sensitivity DIR`: where the thesis's claims change their verdicts as one scenario
// key varies (data/experiments/sensitivity.toml). From DIR/runs.csv's runs named
// SETTING@KEY-VALUE (sensitivity_runs.h) it writes DIR/sensitivity/:
//   sensitivity.csv    S.R., success without contact and time per key, value, setting, planner
//   verdicts.csv       each claim's verdict at each value
//   flips.csv          the neighbouring values between which a verdict changes
//   flips.tex          the paper's table of them
//   sensitivity.md     the same as a section of markdown (also appended to summary.md by `replan report`)
//   COLUMNS.md         the three CSV files' columns
//   figures/           one figure per key and setting (gnuplot), and figures.tex setting them
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/report/sensitivity_flips.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {

struct SensitivityOptions {
  std::filesystem::path folder;
  std::filesystem::path thesis_reference;  // data/reference/, holding claims.toml
  std::filesystem::path plots;             // experiments/report/plots/
  // Where DIR lies within the paper's results folder, "" or "thesis-conditions/": the
  // prefix of figures.tex's paths and of the LaTeX labels, so both presets' sweeps can
  // stand in one paper.
  std::string paper_folder;
};

struct SensitivityOutcome {
  std::size_t sweeps = 0;
  std::vector<VerdictFlip> flips;
};

// The claims of data/reference/claims.toml along every sweep among the runs (none without
// claims.toml), in the order of the sweeps, then of the claims.
std::vector<ClaimAlongSweep> sensitivity_claims(const std::vector<RunResult>& runs,
                                                const std::filesystem::path& thesis_reference);

// Throws std::runtime_error when gnuplot is not installed (before anything is written),
// runs.csv does not read or holds no sensitivity runs, or gnuplot fails.
SensitivityOutcome write_sensitivity(const SensitivityOptions& options);

}  // namespace replan::experiments
