#include "planners/rtrrtstar/rooted_cost_tree.h"

#include <algorithm>

namespace replan::planners {

RootedCostTree::RootedCostTree(geometry::Point root, geometry::NearestNeighborsKind kind,
                               geometry::LookupCounter& lookups)
    : index_(geometry::make_nearest_neighbors(kind, lookups)) {
  nodes_.push_back({});
  nodes_.back().point = root;
  index_->insert(0, root);
}

std::size_t RootedCostTree::add(geometry::Point point, std::size_t parent) {
  nodes_.push_back({});
  nodes_.back().point = point;
  const std::size_t node = nodes_.size() - 1;
  index_->insert(node, point);
  attach(node, parent, false);
  update_costs(node);
  return node;
}

void RootedCostTree::detach(std::size_t node) {
  Node& n = nodes_[node];
  if (n.parent == no_node) return;
  std::vector<std::size_t>& siblings = nodes_[n.parent].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), node));
  n.parent = no_node;
}

void RootedCostTree::attach(std::size_t node, std::size_t parent, bool blocked) {
  Node& n = nodes_[node];
  n.parent = parent;
  n.edge_length = geometry::distance(nodes_[parent].point, n.point);
  n.edge_blocked = blocked;
  nodes_[parent].children.push_back(node);
}

void RootedCostTree::set_parent(std::size_t node, std::size_t parent) {
  detach(node);
  attach(node, parent, false);
  update_costs(node);
}

void RootedCostTree::set_edge_blocked(std::size_t node, bool blocked) {
  nodes_[node].edge_blocked = blocked;
  update_costs(node);
}

void RootedCostTree::reroot(std::size_t node) {
  if (node == root_) return;
  // The chain from the new root up to the old; edge i joins chain[i] and chain[i + 1] and
  // now hangs chain[i + 1] from chain[i].
  std::vector<std::size_t> chain;
  std::vector<bool> blocked;
  for (std::size_t at = node; at != no_node; at = nodes_[at].parent) {
    chain.push_back(at);
    blocked.push_back(nodes_[at].edge_blocked);
  }
  for (const std::size_t at : chain) detach(at);
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) attach(chain[i + 1], chain[i], blocked[i]);
  root_ = node;
  nodes_[node].edge_blocked = false;
  nodes_[node].edge_length = 0;
  update_costs(node);
}

void RootedCostTree::update_costs(std::size_t node) {
  std::vector<std::size_t> stack{node};
  while (!stack.empty()) {
    const std::size_t at = stack.back();
    stack.pop_back();
    Node& n = nodes_[at];
    if (n.parent == no_node) {
      n.cost = 0;
    } else {
      n.cost = n.edge_blocked ? unreachable : nodes_[n.parent].cost + n.edge_length;
    }
    stack.insert(stack.end(), n.children.begin(), n.children.end());
  }
}

std::vector<std::size_t> RootedCostTree::branch_to(std::size_t node) const {
  std::vector<std::size_t> branch;
  for (std::size_t at = node; at != no_node; at = nodes_[at].parent) branch.push_back(at);
  std::reverse(branch.begin(), branch.end());
  return branch;
}

void RootedCostTree::append_edges(std::vector<geometry::Segment>& out) const {
  for (const Node& n : nodes_) {
    if (n.parent != no_node) out.push_back({nodes_[n.parent].point, n.point});
  }
}

}  // namespace replan::planners
