// Which of the thesis's rankings hold in our runs: in each scenario that reproduces one of
// its settings, the thesis's order of the planners by time to goal (lower is better) and by
// success rate (higher is better) beside ours, pair by pair, with Kendall's tau-b.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/report/ranking.h"
#include "experiments/report/report_summary.h"
#include "experiments/report/report_thesis.h"

namespace replan::experiments {

enum class RankedMeasure { time_to_goal, success_rate };

// Two planners the thesis orders strictly, and what our runs say of them.
struct RankedPair {
  enum class Verdict { holds, reversed, tied };
  std::string better;  // by the thesis
  std::string worse;
  Verdict ours = Verdict::holds;
  // Time to goal only: whether our two 95 % bootstrap intervals of the mean are disjoint,
  // i.e. our order is more than the noise of the runs.
  std::optional<bool> clear;
};

struct RankingComparison {
  std::string scenario;
  std::string source;  // the thesis's table or figure
  bool approximate = false;
  RankedMeasure measure = RankedMeasure::time_to_goal;
  // The planners both the thesis and our runs have a value for, in the thesis's table's
  // order, and then ranked, best first.
  std::vector<std::string> planners;
  std::vector<RankedValue> thesis;
  std::vector<RankedValue> ours;
  std::vector<RankedPair> pairs;  // every pair the thesis orders strictly
  std::size_t thesis_ties = 0;    // pairs the thesis gives the same value
  // Undefined when every planner ties in one of the rankings, or fewer than two are ranked.
  std::optional<double> kendall_tau_b;

  std::size_t held() const;
};

// Kendall's tau-b of two rankings of the same items, given as their values (lower or
// higher is better alike, as long as both are the same kind); nullopt when undefined.
std::optional<double> kendall_tau_b(const std::vector<double>& first, const std::vector<double>& second);

// Per scenario with the thesis's numbers, by scenario name: time to goal, then success rate.
std::vector<RankingComparison> compare_rankings(const Summary& summary, const ThesisReference& thesis);

// A section for summary.md.
void write_rankings_markdown(const std::vector<RankingComparison>& comparisons, std::ostream& out);

// Two tables (booktabs, graphicx for the rotated headings), one per measure: for each
// planner and scenario the thesis's rank and ours, then the pairs held and tau-b.
void write_rankings_latex(const std::vector<RankingComparison>& comparisons, const std::filesystem::path& file);

}  // namespace replan::experiments
