// The graph D* Lite and the wavefront navigator search: an 8-connected lattice of points
// spaced `cell_size` apart over the map's bounds, plus two anchors, the robot and the goal,
// each joined to the 4 x 4 lattice points around it and to the other anchor. An edge costs
// its length when the known world certifies its segment free (one counted check, C.C.)
// and infinity otherwise.
//
// Edges are certified lazily, when a search first asks for their cost, and the answer is
// cached until the known world changes near the edge: a free edge is forgotten when an
// obstacle appears or moves onto its bounding box, a blocked one when a moving obstacle
// leaves it (an exact bounding-box test against the changed boxes, uncounted like DRRT's
// culling of its edges; the new answer is a counted check when asked for). Searches learn
// from invalidate() and set_robot() which vertices had an edge forgotten, to update them.
//
// Why the anchors: the robot drives the smoothed path, off the lattice, and the thesis's
// goals are not lattice points; 4 x 4 rather than the 4 corners of the robot's cell, so
// that near an obstacle's corner some anchor edge still runs on the robot's side of it.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "geometry/collision/collision_checker.h"
#include "geometry/exact/primitives.h"
#include "planners/core/world_changes.h"

namespace replan::planners {

class Lattice {
 public:
  using Vertex = std::uint32_t;
  static constexpr double unreachable = std::numeric_limits<double>::infinity();

  // The lattice point (0, 0) is the bounds' minimum corner; `scope` is what the edges are
  // certified against (dstar-lite: static and moving; the wavefront: static only).
  Lattice(const geometry::Box& bounds, double cell_size, geometry::ObstacleScope scope, geometry::Point robot,
          geometry::Point goal);

  // The lattice points are 0 .. lattice_size() - 1, then the robot, then the goal.
  std::size_t lattice_size() const { return columns_ * rows_; }
  std::size_t vertex_count() const { return lattice_size() + 2; }
  Vertex robot() const { return static_cast<Vertex>(lattice_size()); }
  Vertex goal() const { return static_cast<Vertex>(lattice_size() + 1); }
  geometry::Point point(Vertex v) const;
  double cell_size() const { return cell_size_; }

  // The vertices joined to `v` by an edge, in a fixed order (out is cleared first).
  void neighbours(Vertex v, std::vector<Vertex>& out) const;
  // The edge's length if `known` certifies it free, else `unreachable`; `u` and `v` must be
  // neighbours. Asks `known` only when the answer is not cached.
  double cost(Vertex u, Vertex v, const geometry::CollisionChecker& known);

  // Forgets the cached edges the changes may have altered; returns their ends, each once.
  std::vector<Vertex> invalidate(const WorldChanges& changes, double robot_half_size);
  // Moves the robot's anchor; returns the vertices whose edges changed with it (the robot
  // and the lattice points around its old and new places), nothing if it did not move.
  std::vector<Vertex> set_robot(geometry::Point robot);

 private:
  enum class EdgeState : std::uint8_t { unknown, free, blocked };
  static constexpr int block = 4;  // an anchor's 4 x 4 lattice points

  struct Anchor {
    geometry::Point at;
    std::size_t first_column = 0, first_row = 0;  // of its block, clamped into the lattice
    std::vector<EdgeState> edges;                 // block points row by row
  };

  Anchor make_anchor(geometry::Point at) const;
  Vertex lattice_vertex(std::size_t column, std::size_t row) const {
    return static_cast<Vertex>(row * columns_ + column);
  }
  // Where the cached state of the edge between neighbours u and v is kept.
  EdgeState& state_of(Vertex u, Vertex v);
  // The position of lattice point `v` in the anchor's block, or -1 when outside it.
  int block_index(const Anchor& anchor, Vertex v) const;
  Vertex block_vertex(const Anchor& anchor, int index) const;
  void append_block(const Anchor& anchor, std::vector<Vertex>& out) const;

  geometry::Box bounds_;
  double cell_size_;
  geometry::ObstacleScope scope_;
  std::size_t columns_, rows_;
  // Lattice edges, four per point: to the right, down-right, down and down-left.
  std::vector<EdgeState> lattice_edges_;
  Anchor robot_, goal_;
  EdgeState anchors_edge_ = EdgeState::unknown;
};

}  // namespace replan::planners
