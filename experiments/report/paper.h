// `replan paper DIR`: the paper of paper/ set by pdflatex around the tables, figures and
// rankings of a report folder, into DIR/paper.pdf. The paper's sources are copied to
// DIR/paper/ with a generated facts.tex (what the folder's runs were made by), and
// pdflatex runs there twice (for the references), given `\results` as the way to DIR.
// A folder with none of the thesis's scenarios is another experiment: facts.tex then sets
// \thesisfalse, and experiment.tex and results.tex beside it give that experiment's
// settings, planners, tables and figures in place of the thesis's sections.
#pragma once

#include <filesystem>

namespace replan::experiments {

struct PaperOptions {
  std::filesystem::path folder;  // a report folder: `replan report` and `replan figures` have run
  std::filesystem::path source;  // paper/
};

// Returns DIR/paper.pdf. Throws std::runtime_error when pdflatex is not installed, the
// folder has no report, or pdflatex fails (with TeX's first error and the log's name).
std::filesystem::path build_paper(const PaperOptions& options);

}  // namespace replan::experiments
