// `replan collide`: answers collision queries against a map, one per input line, so
// users can check replan's answers against their own.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace replan::experiments {

struct CollideOptions {
  std::filesystem::path map;
  std::optional<double> robot_half_size;  // overrides the map's
  double pbm_scale = 1;
};

// Each input line is `x1 y1 x2 y2` (a segment) or `x y` (a point); '#' starts a comment.
// Each answer is `free`, `blocked <obstacle id>` or `blocked boundary`, naming what the
// motion meets first. Returns how many queries were blocked. Throws std::runtime_error naming
// `input_name` and the line on bad input, or a read error of `input`.
std::size_t run_collide(const CollideOptions& options, std::istream& input, const std::string& input_name,
                        std::ostream& output);

}  // namespace replan::experiments
