#include "planners/mprrt/changed_regions.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "geometry/exact/box_ops.h"

namespace replan::planners {
namespace {

static_assert(ChangedRegions::max_cells_per_side <= 64, "a row's cells are the bits of one 64-bit mask");

std::vector<geometry::Box> inflated_changes(const WorldChanges& changes, double robot_half_size) {
  std::vector<geometry::Box> regions;
  regions.reserve(changes.appeared.size() + changes.moved.size());
  for (const geometry::Obstacle& obstacle : changes.appeared) {
    regions.push_back(geometry::inflate(obstacle.box, robot_half_size));
  }
  for (const MovedObstacle& moved : changes.moved) regions.push_back(geometry::inflate(moved.after, robot_half_size));
  return regions;
}

int cells_along(double length, double cell_size) {
  return std::clamp(static_cast<int>(std::ceil(length / cell_size)), 1, ChangedRegions::max_cells_per_side);
}

}  // namespace

ChangedRegions::ChangedRegions(const WorldChanges& changes, double robot_half_size)
    : ChangedRegions(inflated_changes(changes, robot_half_size)) {}

ChangedRegions::ChangedRegions(std::vector<geometry::Box> regions) : regions_(std::move(regions)) {
  if (regions_.empty()) return;
  extent_ = regions_.front();
  for (const geometry::Box& region : regions_) {
    extent_.min = {std::min(extent_.min.x, region.min.x), std::min(extent_.min.y, region.min.y)};
    extent_.max = {std::max(extent_.max.x, region.max.x), std::max(extent_.max.y, region.max.y)};
  }
  const double cell_size = std::max(min_cell_size, std::max(extent_.width(), extent_.height()) / max_cells_per_side);
  inverse_cell_size_ = 1 / cell_size;
  columns_ = cells_along(extent_.width(), cell_size);
  rows_ = cells_along(extent_.height(), cell_size);
  // Counted first, then filed: one array for every cell's list.
  const std::size_t cell_count = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  cell_starts_.assign(cell_count + 1, 0);
  const auto for_each_cell = [this](const geometry::Box& region, auto visit) {
    const CellRange range = cells_of(region);
    for (int row = range.first_row; row <= range.last_row; ++row) {
      for (int column = range.first_column; column <= range.last_column; ++column) {
        visit(static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column));
      }
    }
  };
  for (const geometry::Box& region : regions_)
    for_each_cell(region, [this](std::size_t cell) { ++cell_starts_[cell + 1]; });
  for (std::size_t cell = 0; cell < cell_count; ++cell) cell_starts_[cell + 1] += cell_starts_[cell];
  filed_.resize(cell_starts_.back());
  std::vector<std::size_t> next(cell_starts_.begin(), cell_starts_.end() - 1);
  for (std::size_t index = 0; index < regions_.size(); ++index) {
    for_each_cell(regions_[index], [&](std::size_t cell) { filed_[next[cell]++] = index; });
  }
  row_occupied_.assign(static_cast<std::size_t>(rows_), 0);
  for (std::size_t cell = 0; cell < cell_count; ++cell) {
    if (cell_starts_[cell] != cell_starts_[cell + 1]) {
      row_occupied_[cell / static_cast<std::size_t>(columns_)] |= std::uint64_t{1}
                                                                  << (cell % static_cast<std::size_t>(columns_));
    }
  }
}

bool ChangedRegions::meet(const geometry::Box& box) const {
  if (regions_.empty() || !geometry::overlaps(box, extent_)) return false;
  const CellRange range = cells_of(box);
  // The range's columns, first_column .. last_column, as bits (last_column < 64).
  const std::uint64_t columns =
      ((std::uint64_t{2} << range.last_column) - 1) & ~((std::uint64_t{1} << range.first_column) - 1);
  for (int row = range.first_row; row <= range.last_row; ++row) {
    const std::size_t row_start = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_);
    for (std::uint64_t occupied = row_occupied_[static_cast<std::size_t>(row)] & columns; occupied != 0;
         occupied &= occupied - 1) {
      const std::size_t cell = row_start + static_cast<std::size_t>(std::countr_zero(occupied));
      for (std::size_t at = cell_starts_[cell]; at < cell_starts_[cell + 1]; ++at) {
        if (geometry::overlaps(box, regions_[filed_[at]])) return true;
      }
    }
  }
  return false;
}

}  // namespace replan::planners
