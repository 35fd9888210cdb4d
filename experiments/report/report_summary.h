// The per (scenario, planner) statistics of runs.csv that every report shows: the
// thesis's columns (S.R., C.C., N.N., time mean ± std) and what the thesis lacked
// (median, a bootstrap interval of the mean, success without contact, a paired test
// against a reference planner).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/report/statistics.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {

struct PlannerSummary {
  std::string scenario;
  std::string planner;
  std::size_t runs = 0;    // rows with status ok
  std::size_t errors = 0;  // rows whose run threw, crashed or timed out
  std::size_t successes = 0;
  std::size_t successes_without_contact = 0;
  std::optional<double> collision_checks_mean;  // over every run, as the thesis's C.C.
  std::optional<double> lookups_mean;           // and N.N.
  // Time to goal over the successful runs, as the thesis's.
  std::optional<double> time_mean;
  std::optional<double> time_std;
  std::optional<double> time_median;
  std::optional<ConfidenceInterval> time_interval;
  // Against the reference planner on the runs both finished (not for the reference
  // itself, nor where it did not run): how many such runs, and the test when one differs.
  std::optional<std::size_t> reference_pairs;
  std::optional<WilcoxonResult> versus_reference;

  std::optional<double> success_rate() const;  // percent
  std::optional<double> success_without_contact_rate() const;
};

struct Summary {
  std::string reference;                 // the planner the others are tested against
  std::vector<PlannerSummary> planners;  // sorted by scenario, then planner
};

// The reference planner: `requested` if given, else "multistage" when it ran, else the
// first planner by name.
Summary summarize(const std::vector<RunResult>& results, const std::optional<std::string>& requested_reference);

// The row of a (scenario, planner), or null when it did not run.
const PlannerSummary* find_summary(const Summary& summary, const std::string& scenario, const std::string& planner);

// summary.csv: one row per (scenario, planner), full precision, empty where undefined.
void write_summary_csv(const Summary& summary, const std::filesystem::path& file);

}  // namespace replan::experiments
