// `replan bench`: the speed race. Each planner solves each problem from scratch, the robot
// held at the start, once per seed; the time to its first solution is measured on the
// wall clock, its path re-checked exactly (geometry/penetration.h), and its collision
// checks and look-ups counted. The summary gives per problem and planner the median time,
// the ratio of the first planner's median to it, the invalid paths and the median C.C.
// and N.N. per solution.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace replan::experiments {

struct BenchOptions {
  // Static scenario files (.toml, moving obstacles off; their [planners.NAME] settings
  // apply) or MovingAI scenario files (.scen: the map beside it, its last, longest problem).
  std::vector<std::filesystem::path> problems;
  // "NAME" or "NAME,key=value,..." with the planner's parameters; the first is the one
  // the others are compared with.
  std::vector<std::string> planners = {"rrt-connect", "ompl:RRTConnect",
                                       "ompl:RRTConnect,motion_validation=ompl-default"};
  int seeds = 50;
  double timeout_seconds = 10;                // per run; a run out of time counts as unsolved
  std::optional<std::filesystem::path> runs;  // one CSV row per run
};

// Prints the summary as a Markdown table. Throws std::runtime_error (ScenarioError for
// a bad file) before any run for a bad problem or planner.
void run_bench(const BenchOptions& options, std::ostream& out);

}  // namespace replan::experiments
