// RRTX's graph (Otte & Frazzoli 2016): nodes with a cost-to-goal g and its one-step
// look-ahead lmc, a shortest-path tree rooted at the goal through parent pointers, the
// neighbour edges each node made when it was added, and the priority queue of nodes whose
// g and lmc differ. This file holds the paper's graph procedures (rewireNeighbors,
// reduceInconsistency, updateLMC, verifyOrphan, propagateDescendants); the planner
// (rrtx.h) decides when to call them. Nothing here asks the known world anything: edges
// are told whether they are blocked.
//
// Edges are undirected: a straight segment is free both ways, so the paper's four sets
// N0+, N0-, Nr+, Nr- are one list of edges per node, and an edge's cost is its length or
// infinity while blocked. The consistency margin epsilon of the paper is 0, so once the
// queue is empty every node's g is exactly its shortest-path cost to the goal over the
// free edges (tests/planners/rrtx_test.cpp compares it with Dijkstra's).
#pragma once

#include <cstddef>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "geometry/exact/primitives.h"

namespace replan::planners {

class RrtxGraph {
 public:
  static constexpr std::size_t no_node = static_cast<std::size_t>(-1);
  static constexpr double unreachable = std::numeric_limits<double>::infinity();

  struct Edge {
    std::size_t a = 0, b = 0;
    double length = 0;
    bool blocked = false;
    std::size_t other(std::size_t end) const { return end == a ? b : a; }
  };

  explicit RrtxGraph(geometry::Point goal);

  // A node with no edges yet, g and lmc infinite.
  std::size_t add_node(geometry::Point point);
  std::size_t add_edge(std::size_t a, std::size_t b, bool blocked);
  // Makes `parent` the parent of `node` and lmc(node) the cost through it: the end of the
  // paper's findParent, for a node just added.
  void set_parent(std::size_t node, std::size_t parent, double lmc);
  // The node is queued if its g and lmc differ (the paper's verifyQueue).
  void verify_queue(std::size_t node);

  // The edge became blocked: a node whose parent edge it was becomes an orphan.
  void block(std::size_t edge);
  // The edge came free: both ends look for a cheaper parent (updateLMC) and are queued.
  void unblock(std::size_t edge);
  // propagateDescendants: the orphans' subtrees are cut off (g and lmc infinite, no
  // parent), and their other neighbours queued to offer new parents.
  void propagate_orphans();
  // reduceInconsistency: pops the queue until it is empty. (The paper stops once the
  // robot's node is consistent; drained, every cost is settled, not only the robot's.)
  void reduce_inconsistency();
  std::size_t size() const { return nodes_.size(); }
  std::size_t goal() const { return 0; }
  geometry::Point point(std::size_t node) const { return nodes_[node].point; }
  double cost_to_goal(std::size_t node) const { return nodes_[node].g; }
  double lookahead(std::size_t node) const { return nodes_[node].lmc; }
  std::size_t parent(std::size_t node) const { return nodes_[node].parent; }
  const std::vector<std::size_t>& edges_of(std::size_t node) const { return nodes_[node].edges; }
  const std::vector<Edge>& edges() const { return edges_; }
  const Edge& edge(std::size_t id) const { return edges_[id]; }
  bool settled() const { return queue_.empty(); }

 private:
  using Key = std::pair<double, double>;  // (min(g, lmc), g), compared lexicographically
  struct Node {
    geometry::Point point;
    double g = unreachable;
    double lmc = unreachable;
    std::size_t parent = no_node;
    std::vector<std::size_t> children;
    std::vector<std::size_t> edges;
    bool queued = false;
    Key key;  // while queued
    bool orphan = false;
  };

  void make_parent_of(std::size_t parent, std::size_t node);
  // rewireNeighbors, for a node whose lmc fell below its g.
  void rewire_neighbors(std::size_t node);
  void update_lmc(std::size_t node);
  void verify_orphan(std::size_t node);
  void dequeue(std::size_t node);
  void settle_first();

  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::set<std::pair<Key, std::size_t>> queue_;
  std::vector<std::size_t> orphans_;
};

}  // namespace replan::planners
