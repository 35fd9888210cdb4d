#include "experiments/report/gnuplot_runner.h"

#include <fstream>

#include "experiments/report/external_program.h"

namespace replan::experiments {

namespace fs = std::filesystem;

std::string gnuplot_quoted(const std::string& text) {
  std::string literal = "'";
  for (const char c : text) literal += c == '\'' ? std::string("''") : std::string(1, c);
  return literal + "'";
}

GnuplotRunner::GnuplotRunner(fs::path plots, fs::path figures)
    : plots_(fs::absolute(plots)), figures_(std::move(figures)) {}

void GnuplotRunner::draw(const std::string& script, const std::vector<std::pair<std::string, std::string>>& variables) {
  std::string settings = "plots=" + gnuplot_quoted(plots_.string());
  for (const auto& [name, value] : variables) settings += "; " + name + "=" + gnuplot_quoted(value);
  const fs::path log = figures_ / "gnuplot.log";
  run_program({"gnuplot", "-e", settings, (plots_ / script).string()}, figures_, log);
  // Each run replaces the log; keep all of them.
  std::ifstream in(log, std::ios::binary);
  log_ << "== " << script << ": " << settings << '\n' << in.rdbuf();
}

void GnuplotRunner::write_log() const {
  std::ofstream out(figures_ / "gnuplot.log", std::ios::binary | std::ios::trunc);
  out << log_.str();
}

}  // namespace replan::experiments
