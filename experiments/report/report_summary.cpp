#include "experiments/report/report_summary.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

#include "geometry/base/csv.h"
#include "geometry/base/number_text.h"

namespace replan::experiments {
namespace {

constexpr std::string_view default_reference = "multistage";

std::string choose_reference(const std::set<std::string>& planners, const std::optional<std::string>& requested) {
  if (requested) return *requested;
  if (planners.contains(std::string(default_reference))) return std::string(default_reference);
  return planners.empty() ? std::string() : *planners.begin();
}

std::map<int, double> successful_times(const std::vector<RunRecord>& runs) {
  std::map<int, double> times;
  for (const RunRecord& run : runs) {
    if (run.success) times[run.run] = *run.time_to_goal;
  }
  return times;
}

PlannerSummary summarize_cell(const std::vector<RunRecord>& runs) {
  PlannerSummary summary;
  summary.runs = runs.size();
  std::vector<double> times;
  std::vector<double> checks;
  std::vector<double> lookups;
  for (const RunRecord& run : runs) {
    if (run.success) {
      ++summary.successes;
      times.push_back(*run.time_to_goal);
    }
    if (run.success_without_contact) ++summary.successes_without_contact;
    checks.push_back(static_cast<double>(run.collision_checks));
    lookups.push_back(static_cast<double>(run.lookups));
  }
  summary.collision_checks_mean = mean(checks);
  summary.lookups_mean = mean(lookups);
  summary.time_mean = mean(times);
  summary.time_std = sample_std(times);
  summary.time_median = median(times);
  summary.time_interval = bootstrap_mean_interval(times);
  return summary;
}

void compare_with_reference(PlannerSummary& summary, const std::map<int, double>& times,
                            const std::map<int, double>& reference_times) {
  std::vector<double> ours;
  std::vector<double> theirs;
  for (const auto& [run, time] : times) {
    if (const auto other = reference_times.find(run); other != reference_times.end()) {
      ours.push_back(time);
      theirs.push_back(other->second);
    }
  }
  summary.reference_pairs = ours.size();
  summary.versus_reference = wilcoxon_signed_rank(ours, theirs);
}

std::string optional_text(const std::optional<double>& value) { return value ? number_text(*value) : std::string(); }

}  // namespace

std::optional<double> PlannerSummary::success_rate() const {
  if (runs == 0) return std::nullopt;
  return 100.0 * static_cast<double>(successes) / static_cast<double>(runs);
}

std::optional<double> PlannerSummary::success_without_contact_rate() const {
  if (runs == 0) return std::nullopt;
  return 100.0 * static_cast<double>(successes_without_contact) / static_cast<double>(runs);
}

const PlannerSummary* find_summary(const Summary& summary, const std::string& scenario, const std::string& planner) {
  for (const PlannerSummary& row : summary.planners) {
    if (row.scenario == scenario && row.planner == planner) return &row;
  }
  return nullptr;
}

Summary summarize(const std::vector<RunResult>& results, const std::optional<std::string>& requested_reference) {
  // (scenario, planner) -> its finished runs, and how many failed (threw, crashed or timed out).
  std::map<std::pair<std::string, std::string>, std::vector<RunRecord>> runs;
  std::map<std::pair<std::string, std::string>, std::size_t> errors;
  std::set<std::string> planners;
  for (const RunResult& result : results) {
    const std::pair cell{result.record.scenario, result.record.planner};
    planners.insert(result.record.planner);
    runs[cell];
    if (result.ok()) {
      runs[cell].push_back(result.record);
    } else {
      ++errors[cell];
    }
  }
  Summary summary;
  summary.reference = choose_reference(planners, requested_reference);
  // runs.csv holds rows in the order runs finished; statistics that draw from the runs
  // (the bootstrap) must not depend on it.
  for (auto& [cell, cell_runs] : runs) std::ranges::sort(cell_runs, {}, &RunRecord::run);
  for (const auto& [cell, cell_runs] : runs) {
    PlannerSummary planner = summarize_cell(cell_runs);
    planner.scenario = cell.first;
    planner.planner = cell.second;
    planner.errors = errors[cell];
    const auto reference = runs.find({cell.first, summary.reference});
    if (cell.second != summary.reference && reference != runs.end()) {
      compare_with_reference(planner, successful_times(cell_runs), successful_times(reference->second));
    }
    summary.planners.push_back(std::move(planner));
  }
  return summary;
}

void write_summary_csv(const Summary& summary, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << csv_line({"scenario", "planner", "runs", "errors", "success_rate", "collision_checks_mean", "lookups_mean",
                   "time_mean", "time_std", "time_median", "time_ci_low", "time_ci_high",
                   "success_without_contact_rate", "reference", "reference_pairs", "wilcoxon_z", "wilcoxon_p"});
  for (const PlannerSummary& planner : summary.planners) {
    const auto& interval = planner.time_interval;
    const auto& test = planner.versus_reference;
    out << csv_line(
        {planner.scenario, planner.planner, std::to_string(planner.runs), std::to_string(planner.errors),
         optional_text(planner.success_rate()), optional_text(planner.collision_checks_mean),
         optional_text(planner.lookups_mean), optional_text(planner.time_mean), optional_text(planner.time_std),
         optional_text(planner.time_median), interval ? number_text(interval->low) : std::string(),
         interval ? number_text(interval->high) : std::string(), optional_text(planner.success_without_contact_rate()),
         planner.reference_pairs ? summary.reference : std::string(),
         planner.reference_pairs ? std::to_string(*planner.reference_pairs) : std::string(),
         test ? number_text(test->z) : std::string(), test ? number_text(test->p_two_sided) : std::string()});
  }
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace replan::experiments
