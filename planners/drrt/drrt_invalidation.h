// DRRT's InvalidateNodes and TrimRRT (Ferguson, Kalra & Stentz 2006; thesis §2.4): when
// obstacles appear or move, the nodes whose edge to the parent they cut are removed from
// the tree together with their descendants.
//
// FindAffectedEdges looks only near the changed obstacles: a uniform grid files every edge
// under the cells its bounding box covers, an obstacle visits the cells its own box covers,
// and an exact bounding-box reject keeps the edges whose extent meets the obstacle's (each
// entry carries its edge's extent, so the reject reads only the cell). Each
// edge kept is decided by one query to the known world, so the repair's checks are counted
// as C.C. and spend the tick's budget like every other check (a private checker holding
// only the changed boxes, or bare exact segment-box tests, would leave them uncounted).
// The answer is still the cut by the changed obstacles: every edge was free in the known
// world before this change (it was checked when added, and again at every change near it),
// and only the changed obstacles differ.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/collision/collision_checker.h"
#include "geometry/exact/primitives.h"
#include "planners/core/rrt_tree.h"
#include "planners/core/world_changes.h"

namespace replan::planners {

// Where what appeared or moved now is, inflated by the robot's half-size exactly as the
// known world inflates it. A moving obstacle's old place only frees space, so it cuts nothing.
std::vector<geometry::Box> changed_obstacle_boxes(const WorldChanges& changes, double robot_half_size);

// The edges of one tree, filed for FindAffectedEdges. Edges are told to it after the tree
// grows; removals need no telling, as dead entries are dropped when an obstacle meets
// them, and all at once when the tree is compacted.
class BranchTrimmer {
 public:
  // Cells of 32 units: a moving obstacle of the robot's size, inflated, covers at most
  // 2 x 2 of them, while few edges span many.
  static constexpr double default_cell_size = 32;

  explicit BranchTrimmer(const geometry::Box& domain, double cell_size = default_cell_size);

  // Forgets every edge, as if newly built for a new tree, keeping the cells' storage.
  void clear();
  // Files the edges of the nodes added since the last call (node ids only grow).
  void file_new_edges(const RrtTree& tree);
  // Files the node's edge again after its parent changed (RrtTree::reroot).
  void refile_edge(const RrtTree& tree, std::size_t node);
  // After RrtTree::compact of `tree`, given its answer: the same edges under their new
  // ids, those of removed nodes dropped.
  void renumber(const RrtTree& tree, const std::vector<std::size_t>& renumbered);
  // InvalidateNodes for every box, then TrimRRT. Returns the points of the removed nodes.
  // Candidates are decided in ascending id, skipping those already removed with an
  // ancestor: the same nodes go as when every affected edge is marked first, with fewer
  // checks when ids grow away from the root (always in a tree that is never re-rooted).
  std::vector<geometry::Point> trim(RrtTree& tree, const std::vector<geometry::Box>& obstacles,
                                    const geometry::CollisionChecker& known);

 private:
  struct CellRange {
    int first_column, last_column, first_row, last_row;
  };
  // An edge as filed: its extent kept with it, so that a visit tests the cell's entries
  // without reading the tree, which only those meeting the obstacle need.
  struct Entry {
    geometry::Box extent;
    std::size_t node;      // standing for the edge to its parent
    std::uint32_t filing;  // the node's filing this entry belongs to
  };
  CellRange cells_of(const geometry::Box& box) const;
  int cell_of(double value, double origin, int count) const;
  std::vector<Entry>& cell(int column, int row);
  // Is the entry the node's edge as it stands: the node still in the tree, not a root,
  // and not filed again since?
  bool current(const RrtTree& tree, const Entry& entry) const;

  geometry::Box domain_;
  double inverse_cell_size_;
  int columns_;
  int rows_;
  std::vector<std::vector<Entry>> cells_;
  std::size_t filed_up_to_ = 0;           // nodes below this id have been filed
  std::vector<std::uint32_t> filings_;    // per node: how often its edge was filed, 0 if never
  std::vector<std::uint32_t> last_seen_;  // per node: the trim that last met it
  std::uint32_t trims_ = 0;
};

}  // namespace replan::planners
