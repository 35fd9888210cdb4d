// Reads experiment files (TOML): which scenarios to run with which planners.
//
//   name = "thesis-dynamic"                  # default: the file's name without .toml
//   scenarios = ["../scenarios/dynamic-map1.toml", "../scenarios/dynamic-map2.toml"]
//   planners = ["rrt-connect"]              # names from `replan list-planners`
//   runs = 10                                # optional: overrides each scenario's runs
//   conditions = "thesis"                    # optional: the preset of scenarios that choose
//                                            # none (experiments/scenario/conditions.h)
//   plugins = ["plugins/libmine.so"]         # optional: planner plugins to load first
//   replays = [2]                            # optional: these runs of every scenario and
//                                            # planner also as replay pages (replays/*.html)
//
// Scenario files and plugins are relative to the experiment file; a sweep file stands for all of its
// scenarios.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/scenario/scenario.h"
#include "planners/catalogue/planner_catalogue.h"

namespace replan::experiments {

struct ExperimentFile {
  std::filesystem::path file;  // absolute
  std::string contents;        // the file as read, for the output folder's manifest
  std::string name;
  std::vector<Scenario> scenarios;  // with `runs` applied
  std::vector<const planners::PlannerDescription*> planners;
  std::vector<int> replays;  // run indices, each within every scenario's runs
};

// Throws ScenarioError naming the file and line of the first problem: bad TOML, an
// unknown key, a value of the wrong type, a missing or bad scenario file (named with its
// own line), an unknown or repeated planner, planner parameters in a scenario that the
// planner does not accept, or a replay of a run a scenario does not have. A file that reads has runs that can start.
ExperimentFile read_experiment_file(const std::filesystem::path& file);

}  // namespace replan::experiments
