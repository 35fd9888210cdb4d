#include "experiments/report/sensitivity_writers.h"

#include <fstream>
#include <stdexcept>
#include <string>

#include "experiments/report/report_latex.h"
#include "geometry/base/csv.h"

namespace replan::experiments {

namespace {

std::string joined(const std::vector<std::string>& names, const std::string& separator) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : separator) + name;
  return text;
}

// The verdict in one letter, for a row of them: H(olds), P(artly), F(ails), a dash without data.
std::string verdict_letter(ClaimResult::Verdict verdict) {
  switch (verdict) {
    case ClaimResult::Verdict::holds:
      return "H";
    case ClaimResult::Verdict::partly:
      return "P";
    case ClaimResult::Verdict::fails:
      return "F";
    case ClaimResult::Verdict::no_data:
      break;
  }
  return "-";
}

std::string flip_text(const VerdictFlip& flip) {
  return verdict_name(flip.from) + " to " + verdict_name(flip.to) + " between " + flip.below + " and " + flip.above;
}

void check_written(std::ofstream& out, const std::filesystem::path& file) {
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

std::string header(const std::vector<ColumnEntry>& columns) {
  std::vector<std::string> names;
  for (const ColumnEntry& column : columns) names.push_back(column.name);
  return csv_line(names);
}

}  // namespace

const std::vector<ColumnEntry>& verdicts_file_dictionary() {
  static const std::vector<ColumnEntry> columns{
      {"claim", "", "the claim's id in claims.toml"},
      {"key", "", "the scenario key the sweep varies"},
      {"value", "the key's", "its value"},
      {"settings", "", "the claim's settings that the sweep has, space-separated: those it is decided on"},
      {"verdict", "", "HOLDS, PARTLY, FAILS or NO DATA, on this value's runs alone"},
  };
  return columns;
}

const std::vector<ColumnEntry>& flips_file_dictionary() {
  static const std::vector<ColumnEntry> columns{
      {"claim", "", "the claim's id in claims.toml"},
      {"key", "", "the scenario key the sweep varies"},
      {"below", "the key's", "the value before the change (values without data are passed over)"},
      {"above", "the key's", "the next value with data, where the verdict differs"},
      {"from", "", "the verdict at below"},
      {"to", "", "the verdict at above"},
  };
  return columns;
}

void write_verdicts_csv(const std::vector<ClaimAlongSweep>& claims, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary);
  out << header(verdicts_file_dictionary());
  for (const ClaimAlongSweep& claim : claims) {
    for (std::size_t i = 0; i < claim.verdicts.size(); ++i) {
      out << csv_line({claim.claim.id, claim.key, claim.value_texts[i], joined(claim.claim.settings, " "),
                       verdict_name(claim.verdicts[i])});
    }
  }
  check_written(out, file);
}

void write_flips_csv(const std::vector<VerdictFlip>& flips, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary);
  out << header(flips_file_dictionary());
  for (const VerdictFlip& flip : flips) {
    out << csv_line({flip.claim, flip.key, flip.below, flip.above, verdict_name(flip.from), verdict_name(flip.to)});
  }
  check_written(out, file);
}

void write_flips_latex(const std::vector<ClaimAlongSweep>& claims, const std::filesystem::path& file,
                       const std::string& label) {
  std::ofstream out(file, std::ios::binary);
  out << "% Written by `replan sensitivity`: where each claim of the thesis changes its verdict.\n"
         "\\begingroup\\footnotesize\n"
         "\\begin{longtable}{@{}p{0.32\\linewidth}p{0.18\\linewidth}p{0.08\\linewidth}p{0.33\\linewidth}@{}}\n"
         "\\caption{The claims' verdicts along each sweep (H holds, P partly, F fails, - no data; lowest value "
         "first), each on the swept settings only, and the values between which a verdict changes.}"
         "\\label{"
      << label
      << "}\\\\\n"
      // The caption and its label once, the column heads on every page.
      << "\\toprule\nClaim & Key & Verdicts & Changes \\\\\n\\midrule\n\\endfirsthead\n"
         "\\toprule\nClaim & Key & Verdicts & Changes \\\\\n\\midrule\n\\endhead\n";
  for (const ClaimAlongSweep& claim : claims) {
    std::string letters;
    for (const ClaimResult::Verdict verdict : claim.verdicts) letters += verdict_letter(verdict);
    std::vector<std::string> changes;
    for (const VerdictFlip& flip : verdict_flips(claim)) changes.push_back(flip_text(flip));
    out << "\\texttt{" << latex_escape(claim.claim.id) << "} & \\texttt{" << latex_escape(claim.key) << "} & \\texttt{"
        << latex_escape(letters) << "} & " << (changes.empty() ? "none" : latex_escape(joined(changes, "; ")))
        << " \\\\\n";
  }
  out << "\\bottomrule\n\\end{longtable}\n\\endgroup\n";
  check_written(out, file);
}

void write_sensitivity_markdown(const std::vector<ClaimAlongSweep>& claims, std::ostream& out) {
  out << "\n## Where the claims' verdicts change\n\n"
         "Each claim of data/reference/claims.toml about a swept setting, decided on each value's runs alone "
         "and on the swept settings only (sensitivity.csv has every planner's S.R., success without contact and "
         "time; verdicts.csv and flips.csv the verdicts and their changes).\n";
  std::string key;
  for (const ClaimAlongSweep& claim : claims) {
    if (claim.key != key) {
      key = claim.key;
      out << "\n### " << key << "\n\n| Claim | Settings |";
      for (const std::string& value : claim.value_texts) out << ' ' << value << " |";
      out << " Changes |\n|:--|:--|";
      for (std::size_t i = 0; i < claim.value_texts.size(); ++i) out << ":--|";
      out << ":--|\n";
    }
    out << "| " << claim.claim.id << " | " << joined(claim.claim.settings, ", ") << " |";
    for (const ClaimResult::Verdict verdict : claim.verdicts) out << ' ' << verdict_name(verdict) << " |";
    std::vector<std::string> changes;
    for (const VerdictFlip& flip : verdict_flips(claim)) changes.push_back(flip_text(flip));
    out << ' ' << (changes.empty() ? "none" : joined(changes, "; ")) << " |\n";
  }
}

}  // namespace replan::experiments
