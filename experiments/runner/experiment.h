// `replan experiment FILE... --out DIR`: every run of the experiment files, on all cores,
// into DIR/runs.csv, resuming what DIR already holds; DIR/manifest.toml describes them.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/runner/experiment_progress.h"
#include "experiments/runner/experiment_runner.h"

namespace replan::experiments {

struct ExperimentOptions {
  std::vector<std::filesystem::path> files;
  std::filesystem::path out;
  std::size_t jobs = 0;              // 0: one per hardware thread
  std::optional<std::string> shard;  // "K/N"
  bool resume = true;                // false: discard the rows DIR holds and start afresh
  bool extend = false;               // resume: accept experiments DIR was not written by
  RunGuards guards;                  // per run; rows that met one are kept on resume
};

struct ExperimentOutcome {
  std::size_t planned = 0;  // the runs of this share of the experiment
  std::size_t skipped = 0;  // already in runs.csv
  std::size_t done = 0;
  std::size_t failures = 0;
};

// Refuses a bad experiment file, a bad shard, another experiment than DIR was written by
// (unless `extend`) or settings that differ from those of the runs DIR already holds,
// before any run starts (ScenarioError, std::invalid_argument,
// std::runtime_error). Progress and a last summary line go to `log`.
ExperimentOutcome run_experiment(const ExperimentOptions& options, std::ostream& log, ProgressLine::Style style);

}  // namespace replan::experiments
