// Turns a binary occupancy grid into few axis-aligned rectangles, so that grid maps (PBM
// images, MovingAI maps) become the rectangle obstacles the planners work with.
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/exact/primitives.h"

namespace replan::geometry {

// Cells (column c, row r), row 0 at the top like the map's y axis; all free at first.
class OccupancyGrid {
 public:
  OccupancyGrid(std::size_t width, std::size_t height) : width_(width), height_(height), cells_(width * height) {}

  std::size_t width() const { return width_; }
  std::size_t height() const { return height_; }
  bool blocked(std::size_t c, std::size_t r) const { return cells_[r * width_ + c]; }
  void set_blocked(std::size_t c, std::size_t r, bool blocked = true) { cells_[r * width_ + c] = blocked; }

 private:
  std::size_t width_;
  std::size_t height_;
  std::vector<bool> cells_;
};

// Boxes whose union is exactly the blocked cells, cell (c, r) being
// [c*scale, (c+1)*scale] x [r*scale, (r+1)*scale], with no two sharing interior points.
// Each box is a maximal horizontal run of blocked cells stacked over the consecutive rows
// that have the very same run. Sorted by top row, then left column.
std::vector<Box> grid_to_boxes(const OccupancyGrid& grid, double scale);

}  // namespace replan::geometry
