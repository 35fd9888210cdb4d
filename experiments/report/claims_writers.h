// The claims' verdicts as the report writes them: claims.csv (one row per comparison), a
// section of summary.md and claims.tex (one row per claim, for the paper).
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/report/claims_evaluation.h"
#include "experiments/runner/column_dictionary.h"

namespace replan::experiments {

// What the claim says of the ratio, in words: "a / b < 0.67", "a / b in [1.45, 1.65]".
std::string claim_form_text(const Claim& claim);
// Where a claim holds: "every setting" when it HOLDS; for PARTLY each setting where every
// comparison holds, and a setting where some do with those: "dynamic-map1 (only vs drrt-adv)".
std::string claim_held_text(const ClaimResult& result);

// claims.csv's columns, in order, for COLUMNS.md.
const std::vector<ColumnEntry>& claims_file_dictionary();
inline constexpr const char* claims_file_description =
    "One row per comparison of a claim of the thesis (data/reference/claims.toml), written by `replan report`.";
inline constexpr const char* today_claims_file_description =
    "One row per comparison of the thesis's conclusion with today's planners (data/reference/today-claims.toml), "
    "written by `replan report` when they ran.";

// Which claims a section of the report decides: the thesis's own, or its conclusion set
// against today's planners.
struct ClaimsSection {
  std::string title;    // the heading in summary.md
  std::string subject;  // its first words: what is decided, and from which file
  std::string caption;  // the LaTeX table's first sentence
  std::string label;    // the LaTeX table's label
};
const ClaimsSection& thesis_claims_section();
const ClaimsSection& today_claims_section();

void write_claims_csv(const std::vector<ClaimResult>& results, const std::filesystem::path& file);
void write_claims_markdown(const std::vector<ClaimResult>& results, const ClaimsSection& section, std::ostream& out);
// A longtable (booktabs): section, words and form, verdict, the settings where it holds.
void write_claims_latex(const std::vector<ClaimResult>& results, const ClaimsSection& section,
                        const std::filesystem::path& file);

}  // namespace replan::experiments
