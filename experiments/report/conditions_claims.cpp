#include "experiments/report/conditions_claims.h"

#include <array>
#include <cstddef>
#include <fstream>
#include <stdexcept>
#include <string>

#include "experiments/report/claims_writers.h"
#include "experiments/report/report_latex.h"
#include "geometry/base/csv.h"

namespace replan::experiments {
namespace {

void require_same_claims(const ConditionsVerdicts& verdicts) {
  bool same = verdicts.today.size() == verdicts.thesis_conditions.size();
  for (std::size_t i = 0; same && i < verdicts.today.size(); ++i) {
    same = verdicts.today[i].claim.id == verdicts.thesis_conditions[i].claim.id;
  }
  if (!same) throw std::invalid_argument("the claims under the two conditions are not the same claims");
}

std::string counts_text(const std::vector<ClaimResult>& results) {
  const std::array<std::size_t, 4> counts = verdict_counts(results);
  return std::to_string(counts[0]) + " HOLDS, " + std::to_string(counts[2]) + " PARTLY, " + std::to_string(counts[1]) +
         " FAILS, " + std::to_string(counts[3]) + " NO DATA";
}

// "HOLDS", or "PARTLY: dynamic-map1, ..." with where it holds.
std::string verdict_text(const ClaimResult& result) {
  const std::string held = claim_held_text(result);
  return verdict_name(result.verdict) +
         (result.verdict == ClaimResult::Verdict::partly && !held.empty() ? ": " + held : std::string());
}

}  // namespace

const std::vector<ColumnEntry>& conditions_claims_file_dictionary() {
  static const std::vector<ColumnEntry> columns{
      {"claim", "", "the claim's id in claims.toml"},
      {"section", "", "the thesis's section it is in"},
      {"verdict_today", "", "HOLDS, PARTLY, FAILS or NO DATA on the runs under today's conditions (runs.csv)"},
      {"holds_in_today", "", "where it holds there: every setting, or the settings (and comparisons) of a PARTLY"},
      {"verdict_thesis_conditions", "",
       "its verdict on the runs under the thesis's conditions (thesis-conditions/runs.csv)"},
      {"holds_in_thesis_conditions", "", "where it holds there"},
      {"changes", "", "yes when the two verdicts differ"},
  };
  return columns;
}

void write_conditions_claims_csv(const ConditionsVerdicts& verdicts, const std::filesystem::path& file) {
  require_same_claims(verdicts);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << csv_line({"claim", "section", "verdict_today", "holds_in_today", "verdict_thesis_conditions",
                   "holds_in_thesis_conditions", "changes"});
  for (std::size_t i = 0; i < verdicts.today.size(); ++i) {
    const ClaimResult& today = verdicts.today[i];
    const ClaimResult& preset = verdicts.thesis_conditions[i];
    out << csv_line({today.claim.id, today.claim.section, verdict_name(today.verdict), claim_held_text(today),
                     verdict_name(preset.verdict), claim_held_text(preset),
                     today.verdict == preset.verdict ? "no" : "yes"});
  }
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

void write_conditions_claims_latex(const ConditionsVerdicts& verdicts, const std::filesystem::path& file) {
  require_same_claims(verdicts);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  const std::string head = "\\toprule\n\\S & The thesis's words & Today & The thesis's conditions \\\\\n\\midrule\n";
  out << "% Written by replan report from runs.csv, thesis-conditions/runs.csv and claims.toml; needs "
         "\\usepackage{booktabs,longtable}.\n"
      << "{\\footnotesize\\setlength\\tabcolsep{3.5pt}\n"
      << "\\begin{longtable}{@{}lp{0.38\\linewidth}p{0.26\\linewidth}p{0.26\\linewidth}@{}}\n"
      << "\\caption{The thesis's claims under both conditions: the verdict on the runs under today's conditions and "
         "on those under the thesis's (today: "
      << counts_text(verdicts.today) << "; the thesis's conditions: " << counts_text(verdicts.thesis_conditions)
      << "). A PARTLY names where the claim holds.}\\label{table:conditions-claims}\\\\\n"
      << head << "\\endfirsthead\n"
      << head << "\\endhead\n";
  for (std::size_t i = 0; i < verdicts.today.size(); ++i) {
    const ClaimResult& today = verdicts.today[i];
    const ClaimResult& preset = verdicts.thesis_conditions[i];
    // Ragged cells end with \tabularnewline, which \raggedright leaves alone.
    out << latex_escape(today.claim.section) << " & \\raggedright ``" << latex_escape(today.claim.words) << "'' & "
        << "\\raggedright " << latex_escape(verdict_text(today)) << " & \\raggedright "
        << (today.verdict == preset.verdict ? "" : "\\textbf{") << latex_escape(verdict_text(preset))
        << (today.verdict == preset.verdict ? "" : "}") << " \\tabularnewline\n";
  }
  out << "\\bottomrule\n\\end{longtable}}\n";
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

void write_conditions_claims_markdown(const ConditionsVerdicts& verdicts, std::ostream& out) {
  require_same_claims(verdicts);
  std::size_t changes = 0;
  for (std::size_t i = 0; i < verdicts.today.size(); ++i) {
    changes += verdicts.today[i].verdict != verdicts.thesis_conditions[i].verdict;
  }
  out << "\nClaims (" << verdicts.today.size() << "): today " << counts_text(verdicts.today)
      << "; under the thesis's conditions " << counts_text(verdicts.thesis_conditions) << ". " << changes
      << " change their verdict.\n\n| Claim | § | The thesis's words | Today | The thesis's conditions |\n"
         "|:--|:--|:--|:--|:--|\n";
  for (std::size_t i = 0; i < verdicts.today.size(); ++i) {
    const ClaimResult& today = verdicts.today[i];
    const ClaimResult& preset = verdicts.thesis_conditions[i];
    const std::string mark = today.verdict == preset.verdict ? "" : "**";
    out << "| " << today.claim.id << " | " << today.claim.section << " | “" << today.claim.words << "” | "
        << verdict_text(today) << " | " << mark << verdict_text(preset) << mark << " |\n";
  }
}

}  // namespace replan::experiments
