#include "experiments/report/report_latex.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "experiments/report/report_format.h"

namespace replan::experiments {
namespace {

std::string cell(const std::optional<double>& value, std::string (*format)(double)) {
  return value ? format(*value) : std::string("--");
}

std::string seconds(double value) { return fixed(value, 2); }

// '<' is a text-mode character only in some font encodings.
std::string p_value(double p) {
  const std::string text = p_value_text(p);
  return text.starts_with('<') ? "$<$" + text.substr(1) : text;
}

std::string sanitized(const std::string& name) {
  std::string safe = name;
  std::ranges::replace_if(
      safe,
      [](char c) {
        return !((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
                 c == '.');
      },
      '_');
  return safe;
}

}  // namespace

std::string latex_escape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '\\':
        escaped += "\\textbackslash{}";
        break;
      case '~':
        escaped += "\\textasciitilde{}";
        break;
      case '^':
        escaped += "\\textasciicircum{}";
        break;
      case '&':
      case '%':
      case '$':
      case '#':
      case '_':
      case '{':
      case '}':
        escaped += '\\';
        escaped += c;
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string latex_table_name(const std::string& scenario) { return sanitized(scenario) + ".tex"; }

void write_latex_table(const Summary& summary, const std::string& scenario, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "% Written by replan report from runs.csv; needs \\usepackage{booktabs}.\n"
         "\\begin{table}[htbp]\n\\centering\n"
         "\\caption{Results in \\texttt{"
      << latex_escape(scenario)
      << "}. Time to goal over the successful runs (mean $\\pm$ standard deviation, median, 95\\,\\% bootstrap "
         "interval of the mean); S.R.\\ w/o c.: success without contact; $p$: Wilcoxon signed-rank test of time "
         "against \\texttt{"
      << latex_escape(summary.reference) << "} on the runs where both reached the goal.}\n"
      << "\\label{table:" << sanitized(scenario) << "}\n"
      << "\\begin{tabular}{lrrrrr@{\\,$\\pm$\\,}lrcrr}\n\\toprule\n"
      << "Algorithm & Runs & S.R.[\\%] & C.C. & N.N. & \\multicolumn{2}{c}{Time[s]} & Median[s] & 95\\,\\% CI[s] & "
         "S.R.\\ w/o c.[\\%] & $p$ \\\\\n\\midrule\n";
  for (const PlannerSummary& planner : summary.planners) {
    if (planner.scenario != scenario) continue;
    const auto& interval = planner.time_interval;
    out << latex_escape(planner.planner) << " & " << planner.runs << " & " << cell(planner.success_rate(), percent_text)
        << " & " << cell(planner.collision_checks_mean, count_text) << " & " << cell(planner.lookups_mean, count_text)
        << " & " << cell(planner.time_mean, seconds) << " & " << cell(planner.time_std, seconds) << " & "
        << cell(planner.time_median, seconds) << " & "
        << (interval ? "[" + seconds(interval->low) + ", " + seconds(interval->high) + "]" : std::string("--")) << " & "
        << cell(planner.success_without_contact_rate(), percent_text) << " & "
        << (planner.versus_reference ? p_value(planner.versus_reference->p_two_sided) : std::string("--")) << " \\\\\n";
  }
  out << "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace replan::experiments
