// Reads the starting squares of moving obstacles (data/maps/*-dynamic.moving.txt): one
// `x y half_size` a line, '#' starting a comment, as data/maps/README.md describes.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "geometry/exact/primitives.h"

namespace replan::experiments {

struct MovingObstaclePosition {
  geometry::Point centre;
  double half_size = 0;
  std::size_t line = 0;  // in the file, for messages
};

// Throws ScenarioError naming `source` and the line of a bad one.
std::vector<MovingObstaclePosition> parse_moving_positions(std::istream& in, const std::string& source);
std::vector<MovingObstaclePosition> read_moving_positions(const std::filesystem::path& file);

}  // namespace replan::experiments
