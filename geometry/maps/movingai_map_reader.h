// The grid maps and scenarios of the MovingAI pathfinding benchmarks (Sturtevant 2012):
//
//   type octile        a .map file: four header lines, then `height` rows of `width`
//   height H           cells; '.', 'G' and 'S' are free, '@', 'O', 'T' and 'W' blocked
//   width W
//   map
//
// Cell (x = column, y = row from the top) is the unit square [x, x+1] x [y, y+1]; the
// map's y axis points down like the rows, so nothing is flipped.
#pragma once

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "geometry/maps/map.h"

namespace replan::geometry {

// The blocked cells as static rectangle obstacles (grid_to_boxes), bounds [0, W] x [0, H],
// no start or goal. `source` names the map in errors and becomes Map::source.
// Throws MapError.
Map parse_movingai_map(std::istream& in, const std::string& source, double robot_half_size = 0);

// parse_movingai_map() on a file; MapError also when it can't be opened.
Map read_movingai_map(const std::filesystem::path& path, double robot_half_size = 0);

// One line of a .scen file: a start and a goal on a named map, with the length of the
// optimal octile path between them.
struct MovingAiScenario {
  int bucket = 0;
  std::string map_name;
  std::size_t width = 0;  // of the map, in cells
  std::size_t height = 0;
  Point start;  // the centre of the start cell, (x + 0.5, y + 0.5)
  Point goal;   // the centre of the goal cell
  double optimal_length = 0;
  std::size_t line = 0;  // in its .scen file, for errors found later (a start in a wall)
  friend bool operator==(const MovingAiScenario&, const MovingAiScenario&) = default;
};

// A .scen file: "version 1", then one tab-separated line per scenario,
// `bucket map width height start-x start-y goal-x goal-y optimal-length`.
// Throws MapError.
std::vector<MovingAiScenario> parse_movingai_scenarios(std::istream& in, const std::string& source);

// parse_movingai_scenarios() on a file; MapError also when it can't be opened.
std::vector<MovingAiScenario> read_movingai_scenarios(const std::filesystem::path& path);

}  // namespace replan::geometry
