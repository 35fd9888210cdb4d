#include "experiments/report/sensitivity_table.h"

#include <fstream>
#include <stdexcept>

#include "experiments/report/report_summary.h"
#include "geometry/base/csv.h"
#include "geometry/base/number_text.h"

namespace replan::experiments {

namespace {

std::string optional_text(const std::optional<double>& value) { return value ? number_text(*value) : std::string(); }

}  // namespace

const std::vector<ColumnEntry>& sensitivity_file_dictionary() {
  static const std::vector<ColumnEntry> columns{
      {"key", "", "the scenario key the sweep varies"},
      {"value", "the key's", "its value, as the scenario's name writes it"},
      {"setting", "", "the thesis's setting the runs stand for (a name of claims.toml's settings)"},
      {"planner", "", "the planner"},
      {"runs", "count", "runs that finished (status ok)"},
      {"success_rate", "percent", "runs that reached the goal before the cutoff (the thesis's S.R.)"},
      {"success_without_contact_rate", "percent", "runs that reached the goal without touching an obstacle"},
      {"time_mean", "simulated seconds", "mean time to goal over the runs that reached it"},
      {"time_low", "simulated seconds", "lower end of its 95 % percentile bootstrap interval"},
      {"time_high", "simulated seconds", "upper end of that interval"},
  };
  return columns;
}

std::vector<SensitivityRow> sensitivity_rows(const std::vector<SensitivitySweep>& sweeps) {
  std::vector<SensitivityRow> rows;
  for (const SensitivitySweep& sweep : sweeps) {
    for (const SensitivityValue& value : sweep.values) {
      for (const PlannerSummary& planner : summarize(value.runs, std::nullopt).planners) {
        rows.push_back({sweep.key, value.text, value.value, planner.scenario, planner.planner, planner.runs,
                        planner.success_rate(), planner.success_without_contact_rate(), planner.time_mean,
                        planner.time_interval});
      }
    }
  }
  return rows;
}

void write_sensitivity_csv(const std::vector<SensitivityRow>& rows, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary);
  std::vector<std::string> header;
  for (const ColumnEntry& column : sensitivity_file_dictionary()) header.push_back(column.name);
  out << csv_line(header);
  for (const SensitivityRow& row : rows) {
    out << csv_line({row.key, row.value_text, row.setting, row.planner, std::to_string(row.runs),
                     optional_text(row.success_rate), optional_text(row.success_without_contact_rate),
                     optional_text(row.time_mean),
                     row.time_interval ? number_text(row.time_interval->low) : std::string(),
                     row.time_interval ? number_text(row.time_interval->high) : std::string()});
  }
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace replan::experiments
