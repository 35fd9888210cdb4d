// `replan run`: one run of one planner in one scenario, its record as JSON on standard
// output, and optionally its per-tick trace, a picture and a replay page.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace replan::experiments {

struct RunCommandOptions {
  std::filesystem::path scenario;
  std::string planner;
  int run = 0;
  std::optional<std::string> variant;  // which scenario of a sweep file
  std::optional<std::filesystem::path> trace;
  std::optional<std::filesystem::path> svg;
  std::optional<std::filesystem::path> html;  // the replay page
};

// Throws ScenarioError, MapError or std::runtime_error with a message for the user.
void run_run(const RunCommandOptions& options, std::ostream& out);

}  // namespace replan::experiments
