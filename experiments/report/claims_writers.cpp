#include "experiments/report/claims_writers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "experiments/report/report_format.h"
#include "geometry/base/csv.h"
#include "geometry/base/number_text.h"

namespace replan::experiments {
namespace {

// A claim's threshold or band as written: at most two decimals, no trailing zeros.
std::string short_number(double value) {
  std::string text = fixed(value, 2);
  while (text.find('.') != std::string::npos && (text.back() == '0' || text.back() == '.')) text.pop_back();
  return text;
}

std::string metric_label(ClaimMetric metric) {
  switch (metric) {
    case ClaimMetric::time:
      return "mean time to goal";
    case ClaimMetric::time_std:
      return "deviation of time to goal";
    case ClaimMetric::collision_checks:
      return "mean C.C.";
    case ClaimMetric::lookups:
      return "mean N.N.";
    case ClaimMetric::success_rate:
      return "S.R.";
    case ClaimMetric::success_without_contact_rate:
      return "S.R. w/o contact";
  }
  return {};
}

std::string list_text(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string ratio_text(double value) { return std::isfinite(value) ? fixed(value, 2) : std::string("inf"); }

std::string interval_text(const ClaimComparison& comparison) {
  if (!comparison.interval) return "—";
  return ratio_text(comparison.interval->low) + " – " + ratio_text(comparison.interval->high);
}

// TeX's special characters escaped; the planners' and scenarios' names have none but '-'.
std::string latex_text(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (std::string_view("{}$&#_%").find(c) != std::string_view::npos) escaped += '\\';
    if (c == '\\' || c == '^' || c == '~') {
      escaped += "?";
      continue;
    }
    escaped += c;
  }
  return escaped;
}

}  // namespace

const std::vector<ColumnEntry>& claims_file_dictionary() {
  static const std::vector<ColumnEntry> columns{
      {"claim", "", "the claim's id in claims.toml"},
      {"section", "", "the thesis's section it is in"},
      {"verdict", "", "the claim's: HOLDS, PARTLY, FAILS or NO DATA (the same on each of its rows)"},
      {"metric", "",
       "what is compared: time, time_std, collision_checks, lookups, success_rate or success_without_contact_rate"},
      {"kind", "", "less, greater, ratio or drop"},
      {"form", "", "what the claim says of the ratio, in words"},
      {"setting", "", "the scenario, or the pooled ones joined by ' + '"},
      {"a", "", "the planner whose statistic is the numerator"},
      {"b", "", "the planner of the denominator (for a drop, a again)"},
      {"b_setting", "", "where b's runs are from: the setting, or a drop's baseline"},
      {"paired", "", "yes when the runs are paired by scenario and run index"},
      {"a_values", "count", "a's runs in the comparison (the pairs, when paired)"},
      {"b_values", "count", "b's runs in the comparison"},
      {"ratio", "ratio", "the statistic of a over that of b; empty without data"},
      {"ci_low", "ratio", "lower end of the 95 % percentile bootstrap interval of the ratio"},
      {"ci_high", "ratio", "upper end of that interval"},
      {"wilcoxon_z", "standard normal", "Wilcoxon signed-rank statistic of the pairs, normal approximation"},
      {"wilcoxon_p", "probability", "its two-sided p-value, exact up to 50 nonzero differences"},
      {"outcome", "", "this comparison's: holds, fails or no data"},
  };
  return columns;
}

std::string claim_form_text(const Claim& claim) {
  const std::string ratio =
      metric_label(claim.metric) +
      (claim.kind == ClaimKind::drop ? " in the setting / in " + *claim.baseline : " of a / of b");
  switch (claim.kind) {
    case ClaimKind::less:
    case ClaimKind::drop:
      return ratio + " < " + short_number(claim.threshold);
    case ClaimKind::greater:
      return ratio + " > " + short_number(claim.threshold);
    case ClaimKind::ratio:
      return ratio + " in [" + short_number(claim.ratio - claim.tolerance) + ", " +
             short_number(claim.ratio + claim.tolerance) + "]";
  }
  return {};
}

std::string claim_held_text(const ClaimResult& result) {
  if (result.verdict == ClaimResult::Verdict::holds) return "every setting";
  if (result.verdict != ClaimResult::Verdict::partly) return "";
  const Claim& claim = result.claim;
  const bool against_one = claim.kind != ClaimKind::drop && claim.a.size() == 1;  // "vs b, c"
  std::vector<std::string> settings;
  for (std::size_t begin = 0; begin < result.comparisons.size();) {
    const std::string& setting = result.comparisons[begin].setting;
    std::size_t end = begin;
    std::vector<std::string> held;
    for (; end < result.comparisons.size() && result.comparisons[end].setting == setting; ++end) {
      const ClaimComparison& comparison = result.comparisons[end];
      if (comparison.outcome != ClaimComparison::Outcome::holds) continue;
      held.push_back(claim.kind == ClaimKind::drop ? comparison.a
                     : against_one                 ? comparison.b
                                                   : comparison.a + " vs " + comparison.b);
    }
    if (std::ranges::find(result.settings_held, setting) != result.settings_held.end()) {
      settings.push_back(setting);
    } else if (!held.empty()) {
      settings.push_back(setting + " (only " + (against_one ? "vs " : "") + list_text(held) + ")");
    }
    begin = end;
  }
  return list_text(settings);
}

void write_claims_csv(const std::vector<ClaimResult>& results, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << csv_line({"claim", "section", "verdict", "metric", "kind", "form", "setting", "a", "b", "b_setting", "paired",
                   "a_values", "b_values", "ratio", "ci_low", "ci_high", "wilcoxon_z", "wilcoxon_p", "outcome"});
  for (const ClaimResult& result : results) {
    const Claim& claim = result.claim;
    for (const ClaimComparison& comparison : result.comparisons) {
      const auto& interval = comparison.interval;
      const auto& test = comparison.test;
      out << csv_line(
          {claim.id, claim.section, verdict_name(result.verdict), metric_name(claim.metric), kind_name(claim.kind),
           claim_form_text(claim), comparison.setting, comparison.a, comparison.b, comparison.b_setting,
           comparison.paired ? "yes" : "no", std::to_string(comparison.a_values), std::to_string(comparison.b_values),
           comparison.effect ? number_text(*comparison.effect) : std::string(),
           interval ? number_text(interval->low) : std::string(),
           interval ? number_text(interval->high) : std::string(), test ? number_text(test->z) : std::string(),
           test ? number_text(test->p_two_sided) : std::string(), outcome_name(comparison.outcome)});
    }
  }
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

const ClaimsSection& thesis_claims_section() {
  static const ClaimsSection section{
      "The thesis's claims in our runs",
      "Each qualitative claim of the thesis's chapters 4 and 5 (data/reference/claims.toml)",
      "The thesis's claims and their verdicts in our runs.", "table:claims"};
  return section;
}

const ClaimsSection& today_claims_section() {
  static const ClaimsSection section{
      "The thesis's conclusion against today's planners",
      "The thesis's conclusion, that the multi-stage planner outperforms the others, set against today's planners "
      "(data/reference/today-claims.toml), each comparison",
      "The thesis's conclusion set against today's planners, and its verdicts in our runs.", "table:today-claims"};
  return section;
}

void write_claims_markdown(const std::vector<ClaimResult>& results, const ClaimsSection& section, std::ostream& out) {
  const std::array<std::size_t, 4> counts = verdict_counts(results);
  const BootstrapSettings bootstrap;
  out << "\n## " << section.title << "\n\n"
      << section.subject
      << " is decided by the "
         "ratio of a statistic of planner a over that of planner b, per setting: its "
      << percent_text(100 * bootstrap.confidence) << " % percentile-bootstrap interval (" << bootstrap.resamples
      << " resamples, fixed seed; resampling the runs both planners finished with the same run index, as they "
         "share obstacle motion, or, for a drop, each setting's runs on their own). A comparison holds when that "
         "interval lies below (less, drop) or above (greater) the claim's threshold, or overlaps its band "
         "(ratio); a tie (an interval reaching the threshold) does not hold. A claim HOLDS when every comparison "
         "with data holds, FAILS when none does, and is PARTLY true otherwise. p is the two-sided Wilcoxon "
         "signed-rank test on the same pairs.\n\n"
      << results.size() << " claims: " << counts[0] << " HOLDS, " << counts[2] << " PARTLY, " << counts[1] << " FAILS, "
      << counts[3] << " NO DATA.\n";
  // Runs of none of the thesis's settings: the claims say nothing of them.
  if (counts[3] == results.size()) return;
  out << "\n| Claim | § | The thesis's words | Form | Verdict | Holds in |\n|:--|:--|:--|:--|:--|:--|\n";
  for (const ClaimResult& result : results) {
    const Claim& claim = result.claim;
    out << "| " << claim.id << " | " << claim.section << " | “" << claim.words << "” | " << claim_form_text(claim)
        << " | **" << verdict_name(result.verdict) << "** | " << claim_held_text(result) << " |\n";
  }
  out << "\n### The comparisons\n\nThose with data (claims.csv has every one); n counts the pairs, or each side's "
         "runs when unpaired.\n\n| Claim | Setting | a | b | Ratio | 95 % CI | n | p | |\n"
         "|:--|:--|:--|:--|--:|--:|--:|--:|:--|\n";
  for (const ClaimResult& result : results) {
    for (const ClaimComparison& comparison : result.comparisons) {
      if (comparison.outcome == ClaimComparison::Outcome::no_data) continue;
      const std::string b =
          comparison.b_setting == comparison.setting ? comparison.b : comparison.b + " in " + comparison.b_setting;
      const std::string n = comparison.paired
                                ? std::to_string(comparison.a_values)
                                : std::to_string(comparison.a_values) + " / " + std::to_string(comparison.b_values);
      out << "| " << result.claim.id << " | " << comparison.setting << " | " << comparison.a << " | " << b << " | "
          << (comparison.effect ? ratio_text(*comparison.effect) : std::string("—")) << " | "
          << interval_text(comparison) << " | " << n << " | "
          << (comparison.test ? p_value_text(comparison.test->p_two_sided) : std::string("—")) << " | "
          << outcome_name(comparison.outcome) << " |\n";
    }
  }
}

void write_claims_latex(const std::vector<ClaimResult>& results, const ClaimsSection& section,
                        const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "% Written by replan report from runs.csv and claims.toml; needs \\usepackage{booktabs,longtable}.\n"
      << "{\\footnotesize\\setlength\\tabcolsep{3.5pt}\n"
      << "\\begin{longtable}{@{}lp{0.5\\linewidth}lp{0.27\\linewidth}@{}}\n"
      << "\\caption{" << section.caption
      << " Each is the ratio of a statistic of the planners a over that of b, decided by its 95\\,\\% bootstrap "
         "interval (runs paired by index); PARTLY gives where it holds.}\\label{"
      << section.label << "}\\\\\n"
      << "\\toprule\n\\S & The thesis's words, and the form checked & Verdict & Holds in \\\\\n\\midrule\n"
      << "\\endfirsthead\n\\toprule\n\\S & The thesis's words, and the form checked & Verdict & Holds in \\\\\n"
      << "\\midrule\n\\endhead\n";
  for (const ClaimResult& result : results) {
    const Claim& claim = result.claim;
    // Ragged cells: the words and names are long and hyphenated; rows end with
    // \tabularnewline, which \raggedright leaves alone.
    out << latex_text(claim.section) << " & \\raggedright ``" << latex_text(claim.words)
        << "'' {\\scriptsize(a: " << latex_text(list_text(claim.a));
    if (!claim.b.empty()) out << "; b: " << latex_text(list_text(claim.b));
    out << "; " << latex_text(claim_form_text(claim)) << ")} & " << verdict_name(result.verdict) << " & \\raggedright "
        << latex_text(claim_held_text(result)) << " \\tabularnewline\n";
  }
  out << "\\bottomrule\n\\end{longtable}}\n";
  if (results.empty()) out << "No claims were evaluated.\n";
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace replan::experiments
