// replan's own plain-text map format, "replan map version 1":
//
//   # '#' starts a comment, on its own line or after a value; blank lines are ignored
//   replan-map 1                         the first non-comment line
//   bounds <width> <height>              the map is [0,width] x [0,height]; exactly once
//   robot <half-size>                    optional, default 0, >= 0
//   start <x> <y>                        optional
//   goal <x> <y>                         optional
//   rect <xmin> <ymin> <xmax> <ymax>     a static obstacle (closed rectangle)
//   hidden <xmin> <ymin> <xmax> <ymax>   a static obstacle the robot sees only once sensed
//
// Obstacle ids follow file order from 0. Numbers are decimals rounded to the nearest
// double. A start or goal must lie in the bounds and outside every obstacle inflated by
// the robot's half-size (touching counts as inside).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "geometry/maps/map.h"

namespace replan::geometry {

// Reads a map from `in`; `source` names it in errors and becomes Map::source. A given
// robot_half_size replaces the file's before start and goal are checked. Throws MapError.
Map parse_text_map(std::istream& in, const std::string& source, std::optional<double> robot_half_size = std::nullopt);

// parse_text_map() on a file; MapError also when it can't be opened.
Map read_text_map(const std::filesystem::path& path, std::optional<double> robot_half_size = std::nullopt);

// Writes `map` so that parse_text_map() gives it back exactly (numbers in their shortest
// round-trip form). Throws std::invalid_argument for what the format can't hold: bounds
// not starting at the origin, moving obstacles, ids that aren't their index.
void write_text_map(const Map& map, std::ostream& out);

}  // namespace replan::geometry
