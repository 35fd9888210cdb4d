#include "planners/drrt/drrt_invalidation.h"

#include <algorithm>
#include <cmath>

#include "geometry/exact/box_ops.h"

namespace replan::planners {
namespace {

geometry::Box edge_extent(const RrtTree& tree, std::size_t node) {
  return geometry::bounding_box({tree.point(tree.parent(node)), tree.point(node)});
}

int cell_count(double length, double cell_size) { return std::max(1, static_cast<int>(std::ceil(length / cell_size))); }

}  // namespace

std::vector<geometry::Box> changed_obstacle_boxes(const WorldChanges& changes, double robot_half_size) {
  std::vector<geometry::Box> boxes;
  boxes.reserve(changes.appeared.size() + changes.moved.size());
  for (const geometry::Obstacle& obstacle : changes.appeared) {
    boxes.push_back(geometry::inflate(obstacle.box, robot_half_size));
  }
  for (const MovedObstacle& moved : changes.moved) boxes.push_back(geometry::inflate(moved.after, robot_half_size));
  return boxes;
}

BranchTrimmer::BranchTrimmer(const geometry::Box& domain, double cell_size)
    : domain_(domain),
      inverse_cell_size_(1 / cell_size),
      columns_(cell_count(domain.width(), cell_size)),
      rows_(cell_count(domain.height(), cell_size)),
      cells_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_)) {}

// One monotone mapping for filing and visiting, clamped to the grid: a box and an edge
// extent that overlap share at least the cell of a common point, so culling loses nothing.
int BranchTrimmer::cell_of(double value, double origin, int count) const {
  const double cell = std::floor((value - origin) * inverse_cell_size_);
  if (!(cell > 0)) return 0;
  return cell >= count ? count - 1 : static_cast<int>(cell);
}

BranchTrimmer::CellRange BranchTrimmer::cells_of(const geometry::Box& box) const {
  return {cell_of(box.min.x, domain_.min.x, columns_), cell_of(box.max.x, domain_.min.x, columns_),
          cell_of(box.min.y, domain_.min.y, rows_), cell_of(box.max.y, domain_.min.y, rows_)};
}

std::vector<std::size_t>& BranchTrimmer::cell(int column, int row) {
  return cells_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column)];
}

void BranchTrimmer::file_new_edges(const RrtTree& tree) {
  for (; filed_up_to_ < tree.id_bound(); ++filed_up_to_) {
    if (tree.contains(filed_up_to_) && tree.parent(filed_up_to_) != RrtTree::no_parent) {
      refile_edge(tree, filed_up_to_);
    }
  }
}

void BranchTrimmer::refile_edge(const RrtTree& tree, std::size_t node) {
  const CellRange range = cells_of(edge_extent(tree, node));
  for (int row = range.first_row; row <= range.last_row; ++row) {
    for (int column = range.first_column; column <= range.last_column; ++column) cell(column, row).push_back(node);
  }
}

std::vector<geometry::Point> BranchTrimmer::trim(RrtTree& tree, const std::vector<geometry::Box>& obstacles,
                                                 const geometry::CollisionChecker& known) {
  ++trims_;
  last_seen_.resize(tree.id_bound(), 0);
  std::vector<std::size_t> candidates;
  for (const geometry::Box& obstacle : obstacles) {
    const CellRange range = cells_of(obstacle);
    for (int row = range.first_row; row <= range.last_row; ++row) {
      for (int column = range.first_column; column <= range.last_column; ++column) {
        std::vector<std::size_t>& entries = cell(column, row);
        for (std::size_t i = 0; i < entries.size();) {
          const std::size_t node = entries[i];
          // Removed nodes, new roots and edges moved away by a re-rooting leave the cell.
          const bool filed_here = tree.contains(node) && tree.parent(node) != RrtTree::no_parent;
          const geometry::Box extent = filed_here ? edge_extent(tree, node) : geometry::Box{};
          const CellRange now = cells_of(extent);
          if (!filed_here || row < now.first_row || row > now.last_row || column < now.first_column ||
              column > now.last_column) {
            entries[i] = entries.back();
            entries.pop_back();
            continue;
          }
          ++i;
          if (last_seen_[node] == trims_ || !geometry::overlaps(extent, obstacle)) continue;
          last_seen_[node] = trims_;
          candidates.push_back(node);
        }
      }
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<geometry::Point> removed;
  for (const std::size_t node : candidates) {
    if (!tree.contains(node)) continue;
    if (known.is_free(geometry::Segment{tree.point(tree.parent(node)), tree.point(node)})) continue;
    for (const std::size_t gone : tree.remove_subtree(node)) removed.push_back(tree.point(gone));
  }
  return removed;
}

}  // namespace replan::planners
