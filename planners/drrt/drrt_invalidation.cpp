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

std::vector<BranchTrimmer::Entry>& BranchTrimmer::cell(int column, int row) {
  return cells_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column)];
}

bool BranchTrimmer::current(const RrtTree& tree, const Entry& entry) const {
  return tree.contains(entry.node) && tree.parent(entry.node) != RrtTree::no_parent &&
         filings_[entry.node] == entry.filing;
}

void BranchTrimmer::clear() {
  for (std::vector<Entry>& entries : cells_) entries.clear();
  filed_up_to_ = 0;
  filings_.clear();
}

void BranchTrimmer::file_new_edges(const RrtTree& tree) {
  filings_.resize(tree.id_bound(), 0);
  for (; filed_up_to_ < tree.id_bound(); ++filed_up_to_) {
    if (tree.contains(filed_up_to_) && tree.parent(filed_up_to_) != RrtTree::no_parent) {
      refile_edge(tree, filed_up_to_);
    }
  }
}

void BranchTrimmer::refile_edge(const RrtTree& tree, std::size_t node) {
  if (filings_.size() <= node) filings_.resize(tree.id_bound(), 0);
  const Entry entry{edge_extent(tree, node), node, ++filings_[node]};
  const CellRange range = cells_of(entry.extent);
  for (int row = range.first_row; row <= range.last_row; ++row) {
    for (int column = range.first_column; column <= range.last_column; ++column) cell(column, row).push_back(entry);
  }
}

void BranchTrimmer::renumber(const RrtTree& tree, const std::vector<std::size_t>& renumbered) {
  std::vector<std::uint32_t> filings(tree.id_bound(), 0);
  for (std::size_t node = 0; node < filings_.size(); ++node) {
    if (renumbered[node] != RrtTree::no_parent) filings[renumbered[node]] = filings_[node];
  }
  filings_ = std::move(filings);
  for (std::vector<Entry>& entries : cells_) {
    std::size_t kept = 0;
    for (Entry entry : entries) {
      entry.node = renumbered[entry.node];
      if (entry.node != RrtTree::no_parent && current(tree, entry)) entries[kept++] = entry;
    }
    entries.resize(kept);
  }
  // Compaction keeps the nodes' order, so the filed ones still come first.
  filed_up_to_ = static_cast<std::size_t>(std::count_if(renumbered.begin(),
                                                        renumbered.begin() + static_cast<std::ptrdiff_t>(filed_up_to_),
                                                        [](std::size_t node) { return node != RrtTree::no_parent; }));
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
        std::vector<Entry>& entries = cell(column, row);
        for (std::size_t i = 0; i < entries.size();) {
          const Entry& entry = entries[i];
          if (!geometry::overlaps(entry.extent, obstacle)) {
            ++i;
            continue;
          }
          // Removed nodes, new roots and edges filed again after a re-rooting leave the cell.
          if (!current(tree, entry)) {
            entries[i] = entries.back();
            entries.pop_back();
            continue;
          }
          ++i;
          if (last_seen_[entry.node] == trims_) continue;
          last_seen_[entry.node] = trims_;
          candidates.push_back(entry.node);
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
