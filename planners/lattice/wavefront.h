// The wavefront navigation function over the lattice: each vertex's potential is its
// shortest lattice distance to the goal (Dijkstra's algorithm from the goal over certified
// edges), the weighted NF1 of Barraquand & Latombe ("Robot motion planning: a distributed
// representation approach", IJRR 1991; Latombe's book, §7.2). Every reached vertex but
// the goal has a neighbour of lower potential (its predecessor on a shortest path), so
// descending it has no local minima.
//
// Departures: NF1 is a breadth-first wave over grid cells (unit steps); this one is
// Dijkstra's with edge lengths over 8-connected points, so potentials are lattice
// distances. The wave stops once the robot's potential is final (every vertex of lower
// potential is then settled, which is all a descent from the robot visits) and goes on
// from there when the robot moves; it spreads over ticks within the budget. It never
// passes through the robot's anchor, whose edges change as the robot drives, and the
// robot's straight edge to the goal counts only near the goal (joins_robot_to_goal): a
// long one would give the robot a potential below its lattice neighbours' (lattice
// distances exceed straight ones), a minimum where it stands.
#pragma once

#include <queue>
#include <utility>
#include <vector>

#include "planners/core/budget.h"
#include "planners/lattice/lattice.h"

namespace replan::planners {

class Wavefront {
 public:
  using Vertex = Lattice::Vertex;

  explicit Wavefront(Lattice& lattice);

  // Starts the wave again from the goal (the lattice's edges changed).
  void restart();
  // The lattice's robot anchor moved.
  void robot_moved();
  // Spreads the wave until the robot's potential is final; false if the budget ran out.
  bool reach_robot(const geometry::CollisionChecker& known, const Budget& budget);

  // Whether the robot's edge to the goal is part of the navigation function: the robot is
  // within two cells of the goal in both axes.
  bool joins_robot_to_goal() const;
  // A settled vertex's potential (the robot's once reach_robot() returned true); infinite
  // for any other vertex.
  double potential(Vertex v) const {
    return settled_[v] || v == lattice_.robot() ? distance_[v] : Lattice::unreachable;
  }

 private:
  using Entry = std::pair<double, Vertex>;
  void relax_robot_from(Vertex v, const geometry::CollisionChecker& known);

  Lattice& lattice_;
  std::vector<double> distance_;
  std::vector<bool> settled_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue_;
  bool robot_current_ = false;  // the robot's distance covers its anchor's settled neighbours
  std::vector<Vertex> scratch_;
};

}  // namespace replan::planners
