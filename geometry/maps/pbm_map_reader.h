// Maps drawn as PBM images (netpbm's bitmap), plain P1 or raw P4: every black pixel is
// blocked, and the blocked pixels become static rectangle obstacles (grid_to_boxes).
// Pixel (column c, row r from the top) covers [c*s, (c+1)*s] x [r*s, (r+1)*s].
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "geometry/maps/map.h"

namespace replan::geometry {

struct PbmReadOptions {
  double scale = 1;            // map units per pixel, > 0
  double robot_half_size = 0;  // >= 0
};

// Bounds [0, W*s] x [0, H*s]; no start or goal. `source` names the image in errors and
// becomes Map::source. Throws MapError (bad magic, bad dimensions, truncated data).
Map parse_pbm_map(std::istream& in, const std::string& source, const PbmReadOptions& options = {});

// parse_pbm_map() on a file; MapError also when it can't be opened.
Map read_pbm_map(const std::filesystem::path& path, const PbmReadOptions& options = {});

}  // namespace replan::geometry
