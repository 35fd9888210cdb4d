// A uniform grid over configuration-space boxes, answering point and segment queries.
// The grid (geometry/collision/uniform_grid.h) culls exactly; every candidate is then
// decided by the exact test of geometry/exact/exact_segment_box.h. Obstacles can be
// inserted at any time (revealed hidden obstacles) without a rebuild.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/collision/collision_work.h"
#include "geometry/collision/uniform_grid.h"
#include "geometry/exact/box_ops.h"
#include "geometry/exact/contact.h"

namespace replan::geometry {

struct IndexedBox {
  Box box;
  ObstacleId id;
};

class StaticObstacleIndex {
 public:
  // `domain` is the region the grid spans; anything beyond it is filed in the edge cells,
  // which stays correct, only slower.
  StaticObstacleIndex(const Box& domain, double cell_size);

  void insert(ObstacleId id, const Box& box);
  std::size_t size() const { return boxes_.size(); }
  const std::vector<IndexedBox>& boxes() const { return boxes_; }

  // The queries add the cells they read and the rectangles they test to `work`.
  bool is_free(Point p, CollisionWork& work) const;
  bool is_free(const Segment& s, CollisionWork& work) const;
  // The box met first going from the source: least entry parameter, ties to the least id.
  std::optional<Contact> first_contact(const Segment& s, CollisionWork& work) const;

  // Calls `visit(const IndexedBox&)` for every box filed in a cell the segment may cross,
  // a box possibly more than once, until `visit` returns true. Returns whether it stopped.
  template <class Visitor>
  bool visit_candidates(const Segment& s, Visitor&& visit) const {
    return walk_candidates(s, visit, [](double) { return false; });
  }

  // As visit_candidates, and after each cell calls `cell_done(bound)`, where `bound` is a
  // lower bound on the entry parameter of every box the segment meets that has not been
  // visited yet (with a margin of half a cell, far above rounding); `cell_done` returning
  // true stops the walk too. It lets a search for the nearest box stop early.
  template <class Visitor, class CellDone>
  bool walk_candidates(const Segment& s, Visitor&& visit, CellDone&& cell_done) const;

 private:
  // walk_candidates, adding each cell and each candidate offered to `work`; counted in
  // locals, which stay in registers, and added once.
  template <class Visitor, class CellDone>
  bool walk_counted(const Segment& s, CollisionWork& work, Visitor&& visit, CellDone&& cell_done) const {
    std::uint64_t cells = 0;
    std::uint64_t tested = 0;
    const bool stopped = grid_.walk(
        s,
        [&](std::size_t cell) {
          ++cells;
          for (const IndexedBox& candidate : cells_[cell]) {
            ++tested;
            if (visit(candidate)) return true;
          }
          return false;
        },
        cell_done);
    work.cells_walked += cells;
    work.static_rectangles_tested += tested;
    return stopped;
  }

  UniformGrid grid_;
  std::vector<IndexedBox> boxes_;
  std::vector<std::vector<IndexedBox>> cells_;  // copies, so a scan reads one array
};

template <class Visitor, class CellDone>
bool StaticObstacleIndex::walk_candidates(const Segment& s, Visitor&& visit, CellDone&& cell_done) const {
  return grid_.walk(
      s,
      [&](std::size_t cell) {
        for (const IndexedBox& candidate : cells_[cell]) {
          if (visit(candidate)) return true;
        }
        return false;
      },
      cell_done);
}

}  // namespace replan::geometry
