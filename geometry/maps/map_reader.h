// One entry point for every map format replan reads: its own text format (.rmap), PBM
// images (.pbm) and MovingAI grid maps (.map).
#pragma once

#include <filesystem>
#include <optional>

#include "geometry/maps/map.h"

namespace replan::geometry {

struct MapReadOptions {
  std::optional<double> robot_half_size;  // replaces the file's (or the grid formats' 0)
  double pbm_scale = 1;                   // map units per PBM pixel
};

// Chooses the format by the file's first bytes ("replan-map" after comments, "P1" or
// "P4", "type "), by the extension when they tell nothing. Throws MapError, also when
// the file can't be opened or its format can't be told.
Map read_map(const std::filesystem::path& path, const MapReadOptions& options = {});

}  // namespace replan::geometry
