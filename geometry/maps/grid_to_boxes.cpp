#include "geometry/maps/grid_to_boxes.h"

#include <algorithm>
#include <tuple>

namespace replan::geometry {

namespace {

// Blocked columns [begin, end) of one row, stacked from first_row down.
struct Stack {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t first_row = 0;
};

struct CellBox {
  std::size_t first_column, first_row, end_column, end_row;
};

// The row's maximal runs of blocked cells, left to right.
std::vector<Stack> runs_of_row(const OccupancyGrid& grid, std::size_t r) {
  std::vector<Stack> runs;
  for (std::size_t c = 0; c < grid.width();) {
    if (!grid.blocked(c, r)) {
      ++c;
      continue;
    }
    const std::size_t begin = c;
    while (c < grid.width() && grid.blocked(c, r)) ++c;
    runs.push_back({begin, c, r});
  }
  return runs;
}

}  // namespace

std::vector<Box> grid_to_boxes(const OccupancyGrid& grid, double scale) {
  std::vector<CellBox> cell_boxes;
  std::vector<Stack> open;  // stacks reaching the previous row, left to right
  for (std::size_t r = 0; r <= grid.height(); ++r) {
    // A row past the bottom has no runs, which closes every stack still open.
    std::vector<Stack> runs = r < grid.height() ? runs_of_row(grid, r) : std::vector<Stack>{};
    // Both lists are sorted and disjoint within themselves: walk them together, letting a
    // run continue the stack above it when their columns are the same.
    auto run = runs.begin();
    for (const Stack& stack : open) {
      while (run != runs.end() && run->begin < stack.begin) ++run;
      if (run != runs.end() && run->begin == stack.begin && run->end == stack.end) {
        run->first_row = stack.first_row;
      } else {
        cell_boxes.push_back({stack.begin, stack.first_row, stack.end, r});
      }
    }
    open = std::move(runs);
  }
  std::sort(cell_boxes.begin(), cell_boxes.end(), [](const CellBox& a, const CellBox& b) {
    return std::tie(a.first_row, a.first_column) < std::tie(b.first_row, b.first_column);
  });
  std::vector<Box> boxes;
  boxes.reserve(cell_boxes.size());
  // Each coordinate comes from the same product wherever it appears, so neighbouring boxes
  // share their edges exactly whatever rounding the scale brings.
  const auto at = [scale](std::size_t index) { return static_cast<double>(index) * scale; };
  for (const CellBox& cell_box : cell_boxes) {
    boxes.push_back(
        {{at(cell_box.first_column), at(cell_box.first_row)}, {at(cell_box.end_column), at(cell_box.end_row)}});
  }
  return boxes;
}

}  // namespace replan::geometry
