#include "geometry/collision/uniform_grid.h"

#include <stdexcept>

namespace replan::geometry {

namespace {

int cells_along(double length, double cell_size) {
  return std::max(1, static_cast<int>(std::ceil(length / cell_size)));
}

}  // namespace

UniformGrid::UniformGrid(const Box& domain, double cell_size)
    : domain_(domain),
      cell_size_(cell_size),
      inverse_cell_size_(1.0 / cell_size),
      columns_(cells_along(domain.width(), cell_size)),
      rows_(cells_along(domain.height(), cell_size)) {
  if (!(cell_size > 0) || !std::isfinite(cell_size)) {
    throw std::invalid_argument("UniformGrid: the cell size must be positive and finite");
  }
  if (!(domain.min.x <= domain.max.x && domain.min.y <= domain.max.y)) {
    throw std::invalid_argument("UniformGrid: the domain is not a box");
  }
}

}  // namespace replan::geometry
