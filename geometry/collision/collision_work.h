// The primitive work behind the checker's queries (the thesis's C.C. counts queries only):
// the grid cells a query reads and the rectangles it compares with, each test of a
// candidate counted whether a bounding-box comparison or the exact test decides it. A
// rectangle filed in several cells a segment crosses is tested, and counted, once per cell.
#pragma once

#include <cstdint>

namespace replan::geometry {

struct CollisionWork {
  std::uint64_t cells_walked = 0;              // static and moving grids together
  std::uint64_t static_rectangles_tested = 0;  // inflated static rectangles
  std::uint64_t moving_rectangles_tested = 0;  // inflated moving squares
};

}  // namespace replan::geometry
