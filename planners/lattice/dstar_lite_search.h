// D* Lite, Koenig & Likhachev, "D* Lite" (AAAI 2002), in the paper's basic version (not
// its optimised one), with the key modifier k_m of the robot's moves, searching the
// lattice backwards from the goal so that the robot's moves and the world's changes repair
// it instead of restarting it. The heuristic is the straight-line distance to the robot,
// consistent on the lattice whose edges cost their lengths (the anchors' edges included).
//
// Departures from the paper:
// - Edge costs come from the lattice, certified when first asked for; a vertex whose
//   successor has g = infinity asks nothing of that edge, since the term is infinite
//   whatever it costs (every edge a finite term depends on was asked when that g last
//   changed, so the lattice forgetting it brings its ends back here).
// - The search spreads over ticks: changes and robot moves put the vertices they touch in
//   a list of pending updates, and compute() works them off, then runs ComputeShortestPath,
//   stopping when the budget is exhausted and resuming at the next call. The paper's
//   order is kept: all pending updates before the next expansion.
// - The priority queue drops stale entries when they reach the top (lazy deletion) rather
//   than removing them; ties in the key are broken by the lower vertex.
#pragma once

#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

#include "planners/core/budget.h"
#include "planners/lattice/lattice.h"

namespace replan::planners {

class DStarLiteSearch {
 public:
  using Vertex = Lattice::Vertex;

  explicit DStarLiteSearch(Lattice& lattice);

  // The changes the known world went through since the last call.
  void apply(const WorldChanges& changes, double robot_half_size);
  // The robot is now at `robot`.
  void move_robot(geometry::Point robot);
  // Repairs the search; true once the robot's cost to the goal is final.
  bool compute(const geometry::CollisionChecker& known, const Budget& budget);

  // g of the robot: its cost to the goal on the lattice (infinite when none is known).
  double cost_to_goal() const { return g_[lattice_.robot()]; }
  // After compute() returned true with a finite cost: the vertices from the robot to the
  // goal, each next one minimising edge cost plus g.
  std::vector<Vertex> path(const geometry::CollisionChecker& known);

 private:
  using Key = std::pair<double, double>;
  struct Entry {
    Key key;
    Vertex vertex;
    bool operator>(const Entry& other) const { return key != other.key ? key > other.key : vertex > other.vertex; }
  };

  Key key_of(Vertex v) const;
  double heuristic(Vertex v) const;
  void update_vertex(Vertex u, const geometry::CollisionChecker& known);
  void queue(Vertex v, Key key);
  // The smallest live entry's key, dropping stale ones; {inf, inf} when none is left.
  Key top_key();
  void mark_pending(const std::vector<Vertex>& vertices);

  Lattice& lattice_;
  std::vector<double> g_, rhs_;
  std::vector<Key> queued_key_;
  std::vector<bool> in_queue_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue_;
  double key_modifier_ = 0;  // k_m
  geometry::Point last_robot_;
  std::vector<Vertex> pending_;
  std::vector<bool> is_pending_;
  std::vector<Vertex> scratch_;  // neighbour lists
};

}  // namespace replan::planners
