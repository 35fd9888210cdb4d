#include "experiments/report/report_standings.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <stdexcept>

#include "experiments/report/report_format.h"
#include "experiments/report/report_latex.h"

namespace replan::experiments {
namespace {

const RankedValue* find_planner(const std::vector<RankedValue>& values, const std::string& planner) {
  const auto found = std::ranges::find(values, planner, &RankedValue::planner);
  return found == values.end() ? nullptr : &*found;
}

std::string cell(const std::vector<RankedValue>& values, const std::string& planner, bool seconds) {
  const RankedValue* value = find_planner(values, planner);
  if (!value) return "--";
  return (seconds ? fixed(value->value, 2) + " s" : percent_text(value->value) + " %") + " (" +
         std::to_string(value->rank) + ")";
}

std::string mean_rank(const std::optional<double>& rank) { return rank ? fixed(*rank, 2) : std::string("--"); }

}  // namespace

std::vector<ScenarioStandings> standings(const Summary& summary) {
  std::map<std::string, ScenarioStandings> by_scenario;
  for (const PlannerSummary& planner : summary.planners) {
    ScenarioStandings& scenario = by_scenario[planner.scenario];
    scenario.scenario = planner.scenario;
    if (const auto rate = planner.success_without_contact_rate()) {
      scenario.by_success_without_contact.push_back({planner.planner, *rate});
    }
    if (const auto rate = planner.success_rate()) scenario.by_success.push_back({planner.planner, *rate});
    if (planner.time_mean) scenario.by_time.push_back({planner.planner, *planner.time_mean});
  }
  std::vector<ScenarioStandings> result;
  for (auto& [name, scenario] : by_scenario) {
    scenario.by_success_without_contact = ranked(std::move(scenario.by_success_without_contact), false);
    scenario.by_success = ranked(std::move(scenario.by_success), false);
    scenario.by_time = ranked(std::move(scenario.by_time), true);
    result.push_back(std::move(scenario));
  }
  return result;
}

std::vector<OverallStanding> overall_standings(const std::vector<ScenarioStandings>& standings) {
  struct Sums {
    std::size_t scenarios = 0, timed = 0;
    double without_contact = 0, success = 0, time = 0;
  };
  std::map<std::string, Sums> sums;
  for (const ScenarioStandings& scenario : standings) {
    for (const RankedValue& value : scenario.by_success) {
      Sums& sum = sums[value.planner];
      ++sum.scenarios;
      sum.success += static_cast<double>(value.rank);
      if (const RankedValue* other = find_planner(scenario.by_success_without_contact, value.planner)) {
        sum.without_contact += static_cast<double>(other->rank);
      }
      if (const RankedValue* timed = find_planner(scenario.by_time, value.planner)) {
        ++sum.timed;
        sum.time += static_cast<double>(timed->rank);
      }
    }
  }
  std::vector<OverallStanding> overall;
  for (const auto& [planner, sum] : sums) {
    const auto count = static_cast<double>(sum.scenarios);
    OverallStanding standing{planner, sum.scenarios, sum.without_contact / count, sum.success / count, std::nullopt};
    if (sum.timed > 0) standing.time_rank = sum.time / static_cast<double>(sum.timed);
    overall.push_back(standing);
  }
  std::ranges::stable_sort(overall, [](const OverallStanding& a, const OverallStanding& b) {
    if (a.success_without_contact_rank != b.success_without_contact_rank) {
      return a.success_without_contact_rank < b.success_without_contact_rank;
    }
    return a.success_rank < b.success_rank;
  });
  return overall;
}

void write_standings_markdown(const std::vector<ScenarioStandings>& standings, std::ostream& out) {
  out << "\n## Standings of all planners\n\n"
         "Per scenario, every planner by success without contact, by success rate (S.R.) and by mean time to "
         "goal over its successful runs, each with its rank in parentheses (1 is best, ties share a rank); "
         "sorted by success without contact. Then the mean ranks over the scenarios.\n";
  for (const ScenarioStandings& scenario : standings) {
    out << "\n### " << scenario.scenario << "\n\n"
        << "| planner | S.R. w/o contact | S.R. | time to goal |\n| --- | ---: | ---: | ---: |\n";
    for (const RankedValue& value : scenario.by_success_without_contact) {
      out << "| " << value.planner << " | " << cell(scenario.by_success_without_contact, value.planner, false) << " | "
          << cell(scenario.by_success, value.planner, false) << " | " << cell(scenario.by_time, value.planner, true)
          << " |\n";
    }
  }
  out << "\n### Mean ranks over the scenarios\n\n"
      << "| planner | scenarios | S.R. w/o contact | S.R. | time to goal |\n| --- | ---: | ---: | ---: | ---: |\n";
  for (const OverallStanding& standing : overall_standings(standings)) {
    out << "| " << standing.planner << " | " << standing.scenarios << " | "
        << fixed(standing.success_without_contact_rank, 2) << " | " << fixed(standing.success_rank, 2) << " | "
        << mean_rank(standing.time_rank) << " |\n";
  }
}

void write_standings_latex(const std::vector<ScenarioStandings>& standings, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "\\begin{table}[htbp]\n\\centering\n\\caption{Every planner's mean rank over the scenarios by success "
         "without contact, by success rate and by mean time to goal (1 is best; ties share a rank).}\n"
         "\\label{table:standings}\n\\begin{tabular}{lrrrr}\n\\toprule\n"
         "Planner & Scenarios & S.R.\\ w/o contact & S.R. & Time \\\\\n\\midrule\n";
  for (const OverallStanding& standing : overall_standings(standings)) {
    out << latex_escape(standing.planner) << " & " << standing.scenarios << " & "
        << fixed(standing.success_without_contact_rank, 2) << " & " << fixed(standing.success_rank, 2) << " & "
        << mean_rank(standing.time_rank) << " \\\\\n";
  }
  out << "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace replan::experiments
