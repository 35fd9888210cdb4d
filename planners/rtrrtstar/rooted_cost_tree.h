// RT-RRT*'s tree (Naderi, Rajamäki & Hämäläinen 2015): nodes with parent and child links, a
// counted nearest-neighbour index, and each node's cost-to-reach from the root, kept
// current as parents change, edges are found blocked or come free, and the root moves.
// A node whose edge to its parent is blocked, and every node below it, costs infinity,
// as the paper's cost-to-reach of a node behind a dynamic obstacle does.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "geometry/exact/primitives.h"
#include "geometry/nearest/nearest_neighbors.h"

namespace replan::planners {

class RootedCostTree {
 public:
  static constexpr std::size_t no_node = static_cast<std::size_t>(-1);
  static constexpr double unreachable = std::numeric_limits<double>::infinity();

  RootedCostTree(geometry::Point root, geometry::NearestNeighborsKind kind, geometry::LookupCounter& lookups);

  // A node hanging from `parent` by a free edge.
  std::size_t add(geometry::Point point, std::size_t parent);
  // Hangs `node` from `parent` by a free edge; `parent` must not lie below `node`.
  void set_parent(std::size_t node, std::size_t parent);
  void set_edge_blocked(std::size_t node, bool blocked);
  // Makes `node` the root by reversing the edges on its way to the old root; each edge
  // keeps whether it is blocked.
  void reroot(std::size_t node);

  std::size_t root() const { return root_; }
  std::size_t size() const { return nodes_.size(); }
  geometry::Point point(std::size_t node) const { return nodes_[node].point; }
  std::size_t parent(std::size_t node) const { return nodes_[node].parent; }
  double cost(std::size_t node) const { return nodes_[node].cost; }
  bool edge_blocked(std::size_t node) const { return nodes_[node].edge_blocked; }
  // The nodes from the root down to `node`, root first.
  std::vector<std::size_t> branch_to(std::size_t node) const;
  const geometry::NearestNeighbors& index() const { return *index_; }
  void append_edges(std::vector<geometry::Segment>& out) const;

 private:
  struct Node {
    geometry::Point point;
    std::size_t parent = no_node;
    std::vector<std::size_t> children;
    double edge_length = 0;  // to the parent
    bool edge_blocked = false;
    double cost = 0;
  };

  void detach(std::size_t node);
  void attach(std::size_t node, std::size_t parent, bool blocked);
  // The costs of `node` and of everything below it, from its parent's.
  void update_costs(std::size_t node);

  std::vector<Node> nodes_;
  std::size_t root_ = 0;
  std::unique_ptr<geometry::NearestNeighbors> index_;
};

}  // namespace replan::planners
