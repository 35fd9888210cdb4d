// `replan verify`: re-checks a path from any source (ours, OMPL's, a user's) exactly
// against a map and reports every segment in collision, with the obstacles it meets and
// how deep it goes into them (geometry/penetration.h); or re-checks an executed run from its
// trace against the static, revealed and moving obstacles of that run.
#pragma once

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <vector>

#include "geometry/exact/primitives.h"

namespace replan::experiments {

struct VerifyOptions {
  std::filesystem::path map;
  std::filesystem::path path;
  std::optional<double> robot_half_size;  // overrides the map's
  double pbm_scale = 1;
};

// One `x y` waypoint a line; '#' starts a comment, blank lines are skipped. Throws
// std::runtime_error naming the file and line of a bad line (not two numbers, NaN,
// infinity), or the file when it can't be read or holds fewer than two waypoints.
std::vector<geometry::Point> read_path_file(const std::filesystem::path& file);

// Prints one line per obstacle a segment meets (`segment I (x1 y1 -> x2 y2): obstacle ID,
// penetration D`, `boundary` for the map's edge), then a summary; returns how many
// segments collide. Hidden obstacles count: this is the true world.
std::size_t run_verify(const VerifyOptions& options, std::ostream& out);

// `replan verify --scenario S --run I --trace T`: an executed run re-checked from its trace
// (experiments/sim/execution_check.h).
struct VerifyExecutionOptions {
  std::filesystem::path scenario;  // a file of one scenario
  int run = 0;
  std::filesystem::path trace;
};

// Prints one line per contact (`contact at T s: obstacle ID (static|moving|boundary),
// penetration D`), then a summary; returns how many contacts. Throws std::runtime_error (or
// ScenarioError, MapError) on bad input or a trace of another run.
std::size_t run_verify_execution(const VerifyExecutionOptions& options, std::ostream& out);

}  // namespace replan::experiments
