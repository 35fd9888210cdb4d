// sensitivity.csv: per swept key, value, setting and planner, the thesis's S.R., success
// without contact and the mean time to goal with its 95 % bootstrap interval.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/report/sensitivity_runs.h"
#include "experiments/report/statistics.h"
#include "experiments/runner/column_dictionary.h"

namespace replan::experiments {

struct SensitivityRow {
  std::string key;
  std::string value_text;
  double value = 0;
  std::string setting;
  std::string planner;
  std::size_t runs = 0;                                // rows with status ok
  std::optional<double> success_rate;                  // percent
  std::optional<double> success_without_contact_rate;  // percent
  std::optional<double> time_mean;                     // over the runs that reached the goal
  std::optional<ConfidenceInterval> time_interval;
};

// By key, value, setting, planner.
// The statistics are report_summary.h's, so they agree with summary.csv's.
std::vector<SensitivityRow> sensitivity_rows(const std::vector<SensitivitySweep>& sweeps);

// sensitivity.csv's columns, in order, for COLUMNS.md.
const std::vector<ColumnEntry>& sensitivity_file_dictionary();

void write_sensitivity_csv(const std::vector<SensitivityRow>& rows, const std::filesystem::path& file);

}  // namespace replan::experiments
