#include "experiments/report/paper.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/report/external_program.h"
#include "experiments/report/figures.h"
#include "experiments/report/report_latex.h"
#include "experiments/report/report_thesis.h"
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

// Text set as it reads: TeX's special characters escaped.
std::string tex_escaped(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '\\') {
      escaped += "\\textbackslash{}";
    } else if (c == '^' || c == '~') {
      escaped += c == '^' ? "\\textasciicircum{}" : "\\textasciitilde{}";
    } else if (std::string_view("{}$&#_%").find(c) != std::string_view::npos) {
      escaped += '\\';
      escaped += c;
    } else {
      escaped += c;
    }
  }
  return escaped;
}

std::string code(const std::string& text) { return "\\texttt{" + tex_escaped(text) + "}"; }

// The scenarios whose tables, figures and rankings replan.tex's thesis sections set: a
// folder with any of them is (a part of) the thesis's reproduction.
bool is_thesis_scenario(const std::string& scenario) {
  static const std::set<std::string> thesis{"dynamic-map1", "dynamic-map2", "partially-known-map1",
                                            "partially-known-map2", "unknown-map1"};
  return thesis.contains(scenario) || scenario.starts_with("sweep-moving-map1-");
}

// What the paper reads of the folder.
struct FolderFacts {
  std::size_t runs = 0;
  std::vector<std::string> scenarios;  // in the order of runs.csv
  std::vector<std::string> planners;
  std::optional<Manifest> manifest;
  bool thesis = false;
  bool modern = false;     // planners beside the thesis's six ran too
  std::string experiment;  // the experiment files' names without extension, or the folder's
};

FolderFacts read_facts(const fs::path& folder) {
  FolderFacts facts;
  for (const RunResult& result : read_run_results(folder / "runs.csv")) {
    ++facts.runs;
    const RunRecord& record = result.record;
    if (std::ranges::find(facts.scenarios, record.scenario) == facts.scenarios.end()) {
      facts.scenarios.push_back(record.scenario);
    }
    if (std::ranges::find(facts.planners, record.planner) == facts.planners.end()) {
      facts.planners.push_back(record.planner);
    }
  }
  facts.thesis = std::ranges::any_of(facts.scenarios, is_thesis_scenario);
  facts.modern =
      std::ranges::any_of(facts.planners, [](const std::string& planner) { return !is_thesis_planner(planner); });
  facts.manifest = read_manifest(folder);
  // "out/tiny/" names its folder too.
  const fs::path absolute = fs::absolute(folder).lexically_normal();
  facts.experiment = (absolute.has_filename() ? absolute : absolute.parent_path()).filename().string();
  if (facts.manifest && !facts.manifest->experiments.empty()) {
    facts.experiment.clear();
    for (const ManifestExperiment& experiment : facts.manifest->experiments) {
      if (!facts.experiment.empty()) facts.experiment += ", ";
      facts.experiment += fs::path(experiment.file).stem().string();
    }
  }
  return facts;
}

void write_facts(const FolderFacts& facts, const fs::path& file) {
  std::string version = "unknown";
  std::string finished = "unknown";
  std::string machine = "unknown";
  if (facts.manifest && !facts.manifest->invocations.empty()) {
    const ManifestInvocation& last = facts.manifest->invocations.back();
    version = last.version;
    finished = last.finished.empty() ? last.started : last.finished;
    machine = last.machine;
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "% Written by replan paper from the report folder's runs.csv and manifest.toml.\n"
      << "\\newcommand\\resultsruns{" << facts.runs << "}\n"
      << "\\newcommand\\resultsversion{" << tex_text(version) << "}\n"
      << "\\newcommand\\resultsdate{" << tex_text(finished) << "}\n"
      << "\\newcommand\\resultsmachine{" << tex_text(machine) << "}\n"
      << "\\newcommand\\resultsexperiment{" << code(facts.experiment) << "}\n"
      << "\\newcommand\\resultsscenarios{" << facts.scenarios.size() << "}\n"
      << "\\newcommand\\resultsplanners{" << facts.planners.size() << "}\n";
  if (!facts.thesis) out << "\\thesisfalse\n";
  if (facts.modern) out << "\\moderntrue\n";
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

// `key = value; ...` of TOML settings, each breakable after its semicolon, or `none`.
std::string settings_text(const std::map<std::string, std::string>& settings, const std::string& none) {
  std::string text;
  for (const auto& [key, value] : settings) {
    if (!text.empty()) text += "; ";
    text += code(key + " = " + value);
  }
  return text.empty() ? none : text;
}

const ScenarioSettings* recorded_settings(const FolderFacts& facts, const std::string& scenario) {
  if (!facts.manifest) return nullptr;
  const auto found = facts.manifest->scenarios.find(scenario);
  return found == facts.manifest->scenarios.end() ? nullptr : &found->second;
}

// The setup of an experiment other than the thesis's: each scenario's and planner's
// settings as manifest.toml records them.
void write_experiment_setup(const FolderFacts& facts, std::ostream& out) {
  out << "\\paragraph{The scenarios.} Each scenario with every setting it ran with, defaults included.\n"
      << "{\\small\\raggedright\n\\begin{description}\n";
  for (const std::string& scenario : facts.scenarios) {
    out << "\\item[" << code(scenario) << "] ";
    const ScenarioSettings* settings = recorded_settings(facts, scenario);
    out << (settings ? settings_text(settings->keys, "no settings") : "its settings are not recorded in manifest.toml")
        << '\n';
  }
  out << "\\end{description}}\n\n"
      << "\\paragraph{The planners.} Each planner with the parameters it ran with in the first scenario that "
         "records them.\n{\\small\\raggedright\n\\begin{description}\n";
  for (const std::string& planner : facts.planners) {
    out << "\\item[" << code(planner) << "] ";
    const std::map<std::string, std::string>* parameters = nullptr;
    for (const std::string& scenario : facts.scenarios) {
      const ScenarioSettings* settings = recorded_settings(facts, scenario);
      if (!settings) continue;
      if (const auto found = settings->planners.find(planner); found != settings->planners.end()) {
        parameters = &found->second;
        break;
      }
    }
    out << (parameters ? settings_text(*parameters, "no parameters") : "its parameters are not recorded") << '\n';
  }
  out << "\\end{description}}\n";
}

// The results of an experiment other than the thesis's: the table of each scenario and
// the figures that exist in the folder.
void write_experiment_results(const FolderFacts& facts, const fs::path& folder, std::ostream& out) {
  out << "The tables give, per scenario, the success rate (S.R.), the collision checks (C.C.) and "
         "nearest-neighbour look-ups (N.N.), the time to goal as mean $\\pm$ standard deviation over the "
         "successful runs, its median and a bootstrap confidence interval of the mean, and the success "
         "without contact. Times are simulated seconds.\n\n";
  for (const std::string& scenario : facts.scenarios) {
    const std::string table = "tables/" + latex_table_name(scenario);
    if (fs::exists(folder / table)) out << "\\resultinput{" << table << "}\n";
  }
  for (const std::string& scenario : facts.scenarios) {
    const std::string figure = "figures/" + box_plot_name(scenario) + ".pdf";
    if (!fs::exists(folder / figure)) continue;
    out << "\\begin{figure}[htbp]\n  \\centering\n  \\resultgraphic{width=0.6\\textwidth}{" << figure
        << "}\n  \\caption{Time to goal of the successful runs per planner in " << code(scenario)
        << ", on a logarithmic axis: boxes from the first to the third quartile with the median, whiskers to "
           "the farthest run within 1.5 box lengths, the runs beyond as dots, the mean as $+$.}\n"
        << "\\end{figure}\n";
  }
  std::vector<fs::path> sweeps;
  if (fs::is_directory(folder / "figures")) {
    for (const fs::directory_entry& entry : fs::directory_iterator(folder / "figures")) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() == ".pdf" && !name.starts_with("times-") && name != "survivability") {
        sweeps.push_back(entry.path());
      }
    }
  }
  std::ranges::sort(sweeps);
  for (const fs::path& sweep : sweeps) {
    const std::string stem = sweep.stem().string();
    const bool times = stem.ends_with("-times");
    out << "\\begin{figure}[htbp]\n  \\centering\n  \\resultgraphic{width=0.8\\textwidth}{figures/"
        << sweep.filename().string() << "}\n  \\caption{" << (times ? "Time to goal" : "Success rate")
        << " against the swept setting: " << code(stem) << ".}\n\\end{figure}\n";
  }
}

void write_text(const fs::path& file, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "% Written by replan paper from the report folder.\n";
  write(out);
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
  const FolderFacts facts = read_facts(options.folder);
  write_facts(facts, build / "facts.tex");
  if (!facts.thesis) {
    write_text(build / "experiment.tex", [&](std::ostream& out) { write_experiment_setup(facts, out); });
    write_text(build / "results.tex", [&](std::ostream& out) { write_experiment_results(facts, options.folder, out); });
  }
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
