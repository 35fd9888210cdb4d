// Every planner of an experiment ranked, scenario by scenario, three ways: by success
// without contact, by success rate (the thesis's S.R.) and by mean time to goal, and their
// mean ranks over the scenarios, so planners of any origin stand side by side.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/report/ranking.h"
#include "experiments/report/report_summary.h"

namespace replan::experiments {

struct ScenarioStandings {
  std::string scenario;
  // Best first. A planner without a successful run has no time and is not ranked by it.
  std::vector<RankedValue> by_success_without_contact;  // percent
  std::vector<RankedValue> by_success;                  // percent
  std::vector<RankedValue> by_time;                     // seconds
};

struct OverallStanding {
  std::string planner;
  std::size_t scenarios = 0;  // ranked by success in so many
  // Mean ranks over the scenarios the planner is ranked in by that measure.
  double success_without_contact_rank = 0;
  double success_rank = 0;
  std::optional<double> time_rank;
};

std::vector<ScenarioStandings> standings(const Summary& summary);
// Sorted by mean rank of success without contact, then of success, then by name.
std::vector<OverallStanding> overall_standings(const std::vector<ScenarioStandings>& standings);

void write_standings_markdown(const std::vector<ScenarioStandings>& standings, std::ostream& out);
// standings.tex: the overall table, for a paper to \input.
void write_standings_latex(const std::vector<ScenarioStandings>& standings, const std::filesystem::path& file);

}  // namespace replan::experiments
