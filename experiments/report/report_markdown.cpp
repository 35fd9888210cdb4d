#include "experiments/report/report_markdown.h"

#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

#include "experiments/report/report_format.h"
#include "experiments/report/statistics.h"

namespace replan::experiments {
namespace {

constexpr std::string_view none = "—";

std::string or_none(const std::optional<double>& value, const std::function<std::string(double)>& format) {
  return value ? format(*value) : std::string(none);
}

std::string seconds(double value) { return fixed(value, 2); }

// "ours / thesis (ratio)", the ratio only when both are known.
std::string beside(const std::optional<double>& ours, const std::optional<double>& thesis,
                   const std::function<std::string(double)>& format) {
  std::string cell = or_none(ours, format) + " / " + or_none(thesis, format);
  if (ours && thesis && *thesis != 0) cell += " (" + fixed(*ours / *thesis, 2) + ")";
  return cell;
}

void write_planner_table(const Summary& summary, const std::string& scenario, std::ostream& out) {
  out << "| Planner | Runs | Errors | S.R. % | C.C. | N.N. | Time [s] | Median [s] | 95 % CI [s] | S.R. w/o contact % "
         "| "
         "n vs "
      << summary.reference << " | p |\n";
  out << "|:--|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const PlannerSummary& planner : summary.planners) {
    if (planner.scenario != scenario) continue;
    std::string time = or_none(planner.time_mean, seconds);
    if (planner.time_std) time += " ± " + seconds(*planner.time_std);
    const auto& interval = planner.time_interval;
    const std::string ci = interval ? seconds(interval->low) + " – " + seconds(interval->high) : std::string(none);
    const std::string pairs = planner.reference_pairs ? std::to_string(*planner.reference_pairs) : std::string(none);
    const std::string p =
        planner.versus_reference ? p_value_text(planner.versus_reference->p_two_sided) : std::string(none);
    out << "| " << planner.planner << " | " << planner.runs << " | " << planner.errors << " | "
        << or_none(planner.success_rate(), percent_text) << " | " << or_none(planner.collision_checks_mean, count_text)
        << " | " << or_none(planner.lookups_mean, count_text) << " | " << time << " | "
        << or_none(planner.time_median, seconds) << " | " << ci << " | "
        << or_none(planner.success_without_contact_rate(), percent_text) << " | " << pairs << " | " << p << " |\n";
  }
}

void write_thesis_table(const Summary& summary, const std::string& scenario, const ThesisResults& thesis,
                        std::ostream& out) {
  out << "\nThe thesis, " << thesis.source << (thesis.approximate ? ", read off the figures (approximate)" : "")
      << ", and ours: ours / thesis (ratio).\n\n";
  out << "| Thesis planner | Ours | S.R. % | C.C. | N.N. | Time [s] |\n";
  out << "|:--|:--|--:|--:|--:|--:|\n";
  for (const ThesisRow& row : thesis.rows) {
    const PlannerSummary* ours = find_summary(summary, scenario, row.planner);
    const PlannerSummary missing;
    const PlannerSummary& planner = ours ? *ours : missing;
    out << "| " << row.thesis_planner << " | " << row.planner << (ours ? "" : " (not run)") << " | "
        << beside(planner.success_rate(), row.success_rate, percent_text) << " | "
        << beside(planner.collision_checks_mean, row.collision_checks, count_text) << " | "
        << beside(planner.lookups_mean, row.lookups, count_text) << " | "
        << beside(planner.time_mean, row.time_mean, seconds) << " |\n";
  }
}

}  // namespace

void write_summary_markdown(const Summary& summary, const ThesisReference* thesis,
                            const std::filesystem::path& runs_file, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  const BootstrapSettings bootstrap;
  out << "# Results of " << runs_file.string() << "\n\n"
      << "Per scenario and planner: the runs finished and those that failed (errors: threw, crashed or timed out); "
         "S.R., the share of runs "
         "that reached the goal before the cutoff; C.C. and N.N., the mean collision checks and nearest-neighbour "
         "look-ups over all runs; time to goal in simulated seconds over the successful runs: mean ± sample "
         "standard deviation, median and a "
      << percent_text(100 * bootstrap.confidence) << " % percentile-bootstrap interval of the mean ("
      << bootstrap.resamples
      << " resamples, fixed seed); S.R. w/o contact, the share that reached the goal without touching an "
         "obstacle; and a two-sided Wilcoxon signed-rank test of time to goal against "
      << summary.reference
      << " on the n runs both reached the goal (zero differences dropped, mid-ranks for ties; p exact over all "
         "sign patterns up to n = "
      << wilcoxon_exact_max_n << ", from the normal approximation above), p.\n";
  std::string scenario;
  for (const PlannerSummary& planner : summary.planners) {
    if (planner.scenario == scenario) continue;
    scenario = planner.scenario;
    out << "\n## " << scenario << "\n\n";
    write_planner_table(summary, scenario, out);
    if (!thesis) continue;
    if (const std::optional<ThesisResults> results = thesis->for_scenario(scenario)) {
      write_thesis_table(summary, scenario, *results, out);
    }
  }
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace replan::experiments
