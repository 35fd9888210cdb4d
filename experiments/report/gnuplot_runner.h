// Runs the gnuplot scripts of experiments/report/plots/ in a figures folder, each with its
// variables set on the command line, and keeps one log of all of them.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace replan::experiments {

// A gnuplot string literal: single quotes, a quote written twice.
std::string gnuplot_quoted(const std::string& text);

class GnuplotRunner {
 public:
  GnuplotRunner(std::filesystem::path plots, std::filesystem::path figures);

  // Runs `script` in the figures folder with these variables set; throws
  // std::runtime_error naming the log when gnuplot fails.
  void draw(const std::string& script, const std::vector<std::pair<std::string, std::string>>& variables);
  // FIGURES/gnuplot.log: every run's settings and output.
  void write_log() const;

 private:
  std::filesystem::path plots_;
  std::filesystem::path figures_;
  std::ostringstream log_;
};

}  // namespace replan::experiments
