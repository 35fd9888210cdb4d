#include "experiments/report/report_rankings.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include "experiments/report/report_format.h"

namespace replan::experiments {
namespace {

int sign(double value) { return (value > 0) - (value < 0); }

bool lower_is_better(RankedMeasure measure) { return measure == RankedMeasure::time_to_goal; }

std::string measure_name(RankedMeasure measure) {
  return measure == RankedMeasure::time_to_goal ? "time to goal" : "success rate";
}

std::string value_text(RankedMeasure measure, double value) {
  return measure == RankedMeasure::time_to_goal ? fixed(value, 2) + " s" : percent_text(value) + " %";
}

std::optional<double> thesis_value(const ThesisRow& row, RankedMeasure measure) {
  return measure == RankedMeasure::time_to_goal ? row.time_mean : row.success_rate;
}

std::optional<double> our_value(const PlannerSummary& planner, RankedMeasure measure) {
  return measure == RankedMeasure::time_to_goal ? planner.time_mean : planner.success_rate();
}

RankingComparison compare(const std::string& scenario, const ThesisResults& results,
                          const std::map<std::string, const PlannerSummary*>& planners, RankedMeasure measure) {
  RankingComparison comparison;
  comparison.scenario = scenario;
  comparison.source = results.source;
  comparison.approximate = results.approximate;
  comparison.measure = measure;
  std::vector<RankedValue> thesis;
  std::vector<RankedValue> ours;
  std::vector<const PlannerSummary*> summaries;
  for (const ThesisRow& row : results.rows) {
    const auto found = planners.find(row.planner);
    if (found == planners.end()) continue;
    const std::optional<double> theirs = thesis_value(row, measure);
    const std::optional<double> mine = our_value(*found->second, measure);
    if (!theirs || !mine) continue;
    comparison.planners.push_back(row.planner);
    thesis.push_back({row.planner, *theirs});
    ours.push_back({row.planner, *mine});
    summaries.push_back(found->second);
  }
  std::vector<double> thesis_values;
  std::vector<double> our_values;
  for (std::size_t i = 0; i < thesis.size(); ++i) {
    thesis_values.push_back(thesis[i].value);
    our_values.push_back(ours[i].value);
  }
  comparison.kendall_tau_b = kendall_tau_b(thesis_values, our_values);

  const int better_sign = lower_is_better(measure) ? -1 : 1;
  for (std::size_t i = 0; i < thesis.size(); ++i) {
    for (std::size_t j = i + 1; j < thesis.size(); ++j) {
      const int theirs = sign(thesis[i].value - thesis[j].value);
      if (theirs == 0) {
        ++comparison.thesis_ties;
        continue;
      }
      const bool i_better = theirs == better_sign;
      const std::size_t better = i_better ? i : j;
      const std::size_t worse = i_better ? j : i;
      RankedPair pair;
      pair.better = thesis[better].planner;
      pair.worse = thesis[worse].planner;
      const int mine = sign(ours[better].value - ours[worse].value);
      pair.ours = mine == 0             ? RankedPair::Verdict::tied
                  : mine == better_sign ? RankedPair::Verdict::holds
                                        : RankedPair::Verdict::reversed;
      if (measure == RankedMeasure::time_to_goal) {
        const auto& a = summaries[better]->time_interval;
        const auto& b = summaries[worse]->time_interval;
        if (a && b) pair.clear = a->high < b->low || b->high < a->low;
      }
      comparison.pairs.push_back(pair);
    }
  }
  comparison.thesis = ranked(std::move(thesis), lower_is_better(measure));
  comparison.ours = ranked(std::move(ours), lower_is_better(measure));
  return comparison;
}

std::string order_text(const std::vector<RankedValue>& values, RankedMeasure measure) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += values[i].rank == values[i - 1].rank ? " = " : (lower_is_better(measure) ? " < " : " > ");
    text += values[i].planner + " (" + value_text(measure, values[i].value) + ")";
  }
  return text;
}

std::string tau_text(const std::optional<double>& tau) { return tau ? fixed(*tau, 2) : std::string("undefined"); }

// Scenario names come from files: \detokenize prints them as they are, once the
// characters it cannot take are replaced.
std::string latex_name(const std::string& name) {
  std::string safe = name;
  std::ranges::replace_if(
      safe, [](char c) { return c == '\\' || c == '{' || c == '}' || c == '%' || c == '#'; }, '?');
  return "\\texttt{\\detokenize{" + safe + "}}";
}

void write_latex_measure(const std::vector<RankingComparison>& comparisons, RankedMeasure measure, std::ostream& out) {
  std::vector<const RankingComparison*> columns;
  std::vector<std::string> planners;
  for (const RankingComparison& comparison : comparisons) {
    if (comparison.measure != measure || comparison.thesis.empty()) continue;
    columns.push_back(&comparison);
    for (const std::string& planner : comparison.planners) {
      if (std::ranges::find(planners, planner) == planners.end()) planners.push_back(planner);
    }
  }
  if (columns.empty()) return;
  // The thesis's rank / ours; "--" for a planner not ranked in that scenario.
  const auto ranks = [](const RankingComparison& column, const std::string& planner) -> std::string {
    const auto theirs = std::ranges::find(column.thesis, planner, &RankedValue::planner);
    const auto ours = std::ranges::find(column.ours, planner, &RankedValue::planner);
    if (theirs == column.thesis.end() || ours == column.ours.end()) return "--";
    return std::to_string(theirs->rank) + "/" + std::to_string(ours->rank);
  };
  out << "\\begin{table}[htbp]\n\\centering\n\\caption{The thesis's ranking of the planners by "
      << measure_name(measure) << (lower_is_better(measure) ? " (lower is better)" : " (higher is better)")
      << " and ours: each cell is the thesis's rank / ours (1 is best, ties share a rank). Below, the pairs the "
         "thesis orders strictly whose order holds in our runs, and Kendall's $\\tau_b$ of the two rankings.}\n"
      << "\\label{table:rankings-" << (measure == RankedMeasure::time_to_goal ? "time" : "success") << "}\n"
      << "\\begin{tabular}{l" << std::string(columns.size(), 'c') << "}\n\\toprule\n";
  for (const RankingComparison* column : columns) out << " & \\rotatebox{90}{" << latex_name(column->scenario) << "}";
  out << " \\\\\n\\midrule\n";
  for (const std::string& planner : planners) {
    out << latex_name(planner);
    for (const RankingComparison* column : columns) {
      out << " & " << ranks(*column, planner);
    }
    out << " \\\\\n";
  }
  out << "\\midrule\npairs held";
  for (const RankingComparison* column : columns) out << " & " << column->held() << "/" << column->pairs.size();
  out << " \\\\\n$\\tau_b$";
  for (const RankingComparison* column : columns) {
    out << " & " << (column->kendall_tau_b ? "$" + fixed(*column->kendall_tau_b, 2) + "$" : std::string("--"));
  }
  out << " \\\\\n\\bottomrule\n\\end{tabular}\n\\end{table}\n";
}

}  // namespace

std::size_t RankingComparison::held() const {
  return static_cast<std::size_t>(
      std::ranges::count(pairs, RankedPair::Verdict::holds, [](const RankedPair& pair) { return pair.ours; }));
}

std::optional<double> kendall_tau_b(const std::vector<double>& first, const std::vector<double>& second) {
  if (first.size() != second.size()) throw std::invalid_argument("kendall_tau_b: rankings of different lengths");
  double concordant_minus_discordant = 0;
  double untied_first = 0;
  double untied_second = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    for (std::size_t j = i + 1; j < first.size(); ++j) {
      const int a = sign(first[i] - first[j]);
      const int b = sign(second[i] - second[j]);
      concordant_minus_discordant += a * b;
      untied_first += a != 0;
      untied_second += b != 0;
    }
  }
  if (untied_first == 0 || untied_second == 0) return std::nullopt;
  return concordant_minus_discordant / std::sqrt(untied_first * untied_second);
}

std::vector<RankingComparison> compare_rankings(const Summary& summary, const ThesisReference& thesis) {
  std::map<std::string, std::map<std::string, const PlannerSummary*>> by_scenario;
  for (const PlannerSummary& planner : summary.planners) by_scenario[planner.scenario][planner.planner] = &planner;
  std::vector<RankingComparison> comparisons;
  for (const auto& [scenario, planners] : by_scenario) {
    const std::optional<ThesisResults> results = thesis.for_scenario(scenario);
    if (!results) continue;
    for (const RankedMeasure measure : {RankedMeasure::time_to_goal, RankedMeasure::success_rate}) {
      comparisons.push_back(compare(scenario, *results, planners, measure));
    }
  }
  return comparisons;
}

void write_rankings_markdown(const std::vector<RankingComparison>& comparisons, std::ostream& out) {
  out << "\n## The thesis's rankings in our runs\n\n"
         "For each scenario with the thesis's numbers, the planners ordered by mean time to goal (lower is "
         "better) and by success rate (higher is better), the thesis's order and ours, over the planners both "
         "have a value for; how many of the pairs the thesis orders strictly keep their order in our runs; "
         "Kendall's tau-b of the two rankings (1: the same order, -1: reversed); and the pairs that do not "
         "hold. For time, a pair is *clear* when our two 95 % bootstrap intervals of the mean are disjoint.\n";
  std::string scenario;
  for (const RankingComparison& comparison : comparisons) {
    if (comparison.scenario != scenario) {
      scenario = comparison.scenario;
      out << "\n### " << scenario << ": " << comparison.source
          << (comparison.approximate ? " (read off the figures, approximate)" : "") << "\n";
    }
    out << "\n**" << measure_name(comparison.measure) << "**: " << comparison.held() << " of "
        << comparison.pairs.size() << " pairs hold";
    if (comparison.thesis_ties > 0) out << " (" << comparison.thesis_ties << " tied in the thesis)";
    out << "; tau-b " << tau_text(comparison.kendall_tau_b) << ".\n\n"
        << "- thesis: " << order_text(comparison.thesis, comparison.measure) << "\n"
        << "- ours: " << order_text(comparison.ours, comparison.measure) << "\n";
    const char* relation = lower_is_better(comparison.measure) ? " < " : " > ";
    std::string tied;
    for (const RankedPair& pair : comparison.pairs) {
      if (pair.ours == RankedPair::Verdict::tied) {
        tied += (tied.empty() ? "" : ", ") + pair.better + " = " + pair.worse;
      } else if (pair.ours == RankedPair::Verdict::reversed) {
        out << "- reversed: thesis " << pair.better << relation << pair.worse << ", ours " << pair.worse << relation
            << pair.better;
        if (pair.clear) out << (*pair.clear ? " (clear)" : " (within the noise)");
        out << "\n";
      }
    }
    if (!tied.empty()) out << "- tied in ours: " << tied << "\n";
  }
}

void write_rankings_latex(const std::vector<RankingComparison>& comparisons, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "% Written by replan report from runs.csv; needs \\usepackage{booktabs,graphicx}.\n";
  write_latex_measure(comparisons, RankedMeasure::time_to_goal, out);
  write_latex_measure(comparisons, RankedMeasure::success_rate, out);
  if (comparisons.empty()) out << "No scenario of this report reproduces one of the thesis's settings.\n";
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace replan::experiments
