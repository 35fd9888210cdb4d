// The sensitivity figures: per swept key and setting, S.R., success without contact and
// mean time to goal (with its 95 % interval) against the key's value, a line per planner,
// drawn by plots/sensitivity.gp as SVG and PDF, and figures.tex, which sets them in the paper.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/report/sensitivity_table.h"

namespace replan::experiments {

// One block per planner (two blank lines apart, for gnuplot's `index`), headed by a line of
// column names whose second (S.R.'s) is the planner's name; a row per value: value, S.R.,
// success without contact, mean time and its interval's ends ("NaN" where undefined).
void write_sensitivity_data(const std::vector<SensitivityRow>& rows, const std::string& key, const std::string& setting,
                            const std::vector<std::string>& planners, const std::filesystem::path& file);

// Where figures.tex's figures stand in the paper: their folder within the paper's results
// folder ("" or "thesis-conditions/") and the end of their labels ("" or "-thesis-conditions").
struct SensitivityPaperPlace {
  std::string folder;
  std::string label_suffix;
};

// Draws every (key, setting) of the rows into `figures` (data files in figures/data/) and
// writes figures/figures.tex; returns the figures' names without extension.
std::vector<std::string> write_sensitivity_figures(const std::vector<SensitivityRow>& rows,
                                                   const std::filesystem::path& plots,
                                                   const std::filesystem::path& figures,
                                                   const SensitivityPaperPlace& place = {});

}  // namespace replan::experiments
