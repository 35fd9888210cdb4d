#include "experiments/report/paper.h"

#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "experiments/report/external_program.h"
#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

constexpr const char* paper_name = "replan";  // paper/replan.tex

// Text for a TeX macro: the characters TeX treats specially are dropped.
std::string tex_text(const std::string& text) {
  std::string safe;
  for (const char c : text) {
    if (std::string_view("\\{}$&#^_%~").find(c) == std::string_view::npos) safe += c;
  }
  return safe;
}

void write_facts(const fs::path& folder, const fs::path& file) {
  const std::size_t runs = read_runs_file(folder / "runs.csv").size();
  std::string version = "unknown";
  std::string finished = "unknown";
  std::string machine = "unknown";
  if (const std::optional<Manifest> manifest = read_manifest(folder); manifest && !manifest->invocations.empty()) {
    const ManifestInvocation& last = manifest->invocations.back();
    version = last.version;
    finished = last.finished.empty() ? last.started : last.finished;
    machine = last.machine;
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "% Written by replan paper from the report folder's runs.csv and manifest.toml.\n"
      << "\\newcommand\\resultsruns{" << runs << "}\n"
      << "\\newcommand\\resultsversion{" << tex_text(version) << "}\n"
      << "\\newcommand\\resultsdate{" << tex_text(finished) << "}\n"
      << "\\newcommand\\resultsmachine{" << tex_text(machine) << "}\n";
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

// TeX's first error in its output ("./replan.tex:12: Undefined control sequence."), if any.
std::string first_tex_error(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.starts_with("!") || line.find(".tex:") != std::string::npos) return line;
  }
  return {};
}

}  // namespace

fs::path build_paper(const PaperOptions& options) {
  require_program("pdflatex", "texlive-latex-recommended");
  if (!fs::is_directory(options.folder / "tables")) {
    throw std::runtime_error((options.folder / "tables").string() + " does not exist: run `replan report " +
                             options.folder.string() + "` first");
  }
  const fs::path build = options.folder / "paper";
  fs::create_directories(build);
  for (const fs::directory_entry& entry : fs::directory_iterator(options.source)) {
    if (entry.path().extension() == ".tex") {
      fs::copy_file(entry.path(), build / entry.path().filename(), fs::copy_options::overwrite_existing);
    }
  }
  write_facts(options.folder, build / "facts.tex");
  const fs::path log = build / "pdflatex.log";
  // Run twice: the second run resolves the references the first one recorded.
  for (int pass = 0; pass < 2; ++pass) {
    try {
      run_program(
          {"pdflatex", "-interaction=nonstopmode", "-halt-on-error", "-file-line-error",
           std::string("-jobname=") + paper_name, std::string("\\def\\results{..}\\input{") + paper_name + ".tex}"},
          build, log);
    } catch (const std::runtime_error& error) {
      const std::string tex_error = first_tex_error(log);
      throw std::runtime_error(tex_error.empty() ? error.what()
                                                 : "the paper does not compile: " + tex_error + "; see " +
                                                       fs::absolute(log).string());
    }
  }
  const fs::path pdf = options.folder / "paper.pdf";
  fs::copy_file(build / (std::string(paper_name) + ".pdf"), pdf, fs::copy_options::overwrite_existing);
  return pdf;
}

}  // namespace replan::experiments
