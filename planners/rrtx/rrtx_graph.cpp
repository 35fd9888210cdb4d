#include "planners/rrtx/rrtx_graph.h"

#include <algorithm>

namespace replan::planners {

RrtxGraph::RrtxGraph(geometry::Point goal_point) {
  add_node(goal_point);
  nodes_[goal()].g = 0;
  nodes_[goal()].lmc = 0;
}

std::size_t RrtxGraph::add_node(geometry::Point point) {
  nodes_.push_back({});
  nodes_.back().point = point;
  return nodes_.size() - 1;
}

std::size_t RrtxGraph::add_edge(std::size_t a, std::size_t b, bool blocked) {
  edges_.push_back({a, b, geometry::distance(nodes_[a].point, nodes_[b].point), blocked});
  const std::size_t id = edges_.size() - 1;
  nodes_[a].edges.push_back(id);
  nodes_[b].edges.push_back(id);
  return id;
}

void RrtxGraph::set_parent(std::size_t node, std::size_t parent, double lmc) {
  make_parent_of(parent, node);
  nodes_[node].lmc = lmc;
}

void RrtxGraph::make_parent_of(std::size_t parent, std::size_t node) {
  Node& child = nodes_[node];
  if (child.parent != no_node) {
    std::vector<std::size_t>& siblings = nodes_[child.parent].children;
    siblings.erase(std::find(siblings.begin(), siblings.end(), node));
  }
  child.parent = parent;
  nodes_[parent].children.push_back(node);
}

void RrtxGraph::dequeue(std::size_t node) {
  Node& n = nodes_[node];
  if (!n.queued) return;
  queue_.erase({n.key, node});
  n.queued = false;
}

void RrtxGraph::verify_queue(std::size_t node) {
  dequeue(node);
  Node& n = nodes_[node];
  if (n.g == n.lmc) return;
  n.key = {std::min(n.g, n.lmc), n.g};
  queue_.insert({n.key, node});
  n.queued = true;
}

void RrtxGraph::verify_orphan(std::size_t node) {
  dequeue(node);
  if (nodes_[node].orphan) return;
  nodes_[node].orphan = true;
  orphans_.push_back(node);
}

void RrtxGraph::block(std::size_t edge) {
  Edge& e = edges_[edge];
  e.blocked = true;
  if (nodes_[e.a].parent == e.b) verify_orphan(e.a);
  if (nodes_[e.b].parent == e.a) verify_orphan(e.b);
}

void RrtxGraph::unblock(std::size_t edge) {
  Edge& e = edges_[edge];
  e.blocked = false;
  for (const std::size_t end : {e.a, e.b}) {
    update_lmc(end);
    verify_queue(end);
  }
}

void RrtxGraph::propagate_orphans() {
  // Every descendant of an orphan is one: its cost ran through the cut edge.
  for (std::size_t i = 0; i < orphans_.size(); ++i) {
    for (const std::size_t child : nodes_[orphans_[i]].children) verify_orphan(child);
  }
  // The neighbours left in the tree are queued with g made infinite, so that popping them
  // rewires the orphans through them.
  for (const std::size_t orphan : orphans_) {
    std::vector<std::size_t> neighbours{nodes_[orphan].parent};
    for (const std::size_t edge : nodes_[orphan].edges) neighbours.push_back(edges_[edge].other(orphan));
    for (const std::size_t neighbour : neighbours) {
      if (neighbour == no_node || nodes_[neighbour].orphan) continue;
      nodes_[neighbour].g = unreachable;
      verify_queue(neighbour);
    }
  }
  for (const std::size_t orphan : orphans_) {
    Node& n = nodes_[orphan];
    if (n.parent != no_node && !nodes_[n.parent].orphan) {
      std::vector<std::size_t>& siblings = nodes_[n.parent].children;
      siblings.erase(std::find(siblings.begin(), siblings.end(), orphan));
    }
    n.parent = no_node;
    n.children.clear();
    n.g = unreachable;
    n.lmc = unreachable;
  }
  for (const std::size_t orphan : orphans_) nodes_[orphan].orphan = false;
  orphans_.clear();
}

void RrtxGraph::update_lmc(std::size_t node) {
  std::size_t best = no_node;
  double best_lmc = nodes_[node].lmc;
  for (const std::size_t edge : nodes_[node].edges) {
    const Edge& e = edges_[edge];
    const std::size_t neighbour = e.other(node);
    if (e.blocked || nodes_[neighbour].orphan || nodes_[neighbour].parent == node) continue;
    const double through = e.length + nodes_[neighbour].lmc;
    if (through < best_lmc) {
      best = neighbour;
      best_lmc = through;
    }
  }
  if (best != no_node) set_parent(node, best, best_lmc);
}

void RrtxGraph::rewire_neighbors(std::size_t node) {
  const double lmc = nodes_[node].lmc;
  for (const std::size_t edge : nodes_[node].edges) {
    const Edge& e = edges_[edge];
    const std::size_t neighbour = e.other(node);
    if (e.blocked || neighbour == nodes_[node].parent) continue;
    const double through = e.length + lmc;
    if (nodes_[neighbour].lmc > through) {
      set_parent(neighbour, node, through);
      verify_queue(neighbour);
    }
  }
}

void RrtxGraph::reduce_inconsistency() {
  while (!queue_.empty()) settle_first();
}

void RrtxGraph::settle_first() {
  const std::size_t node = queue_.begin()->second;
  dequeue(node);
  Node& n = nodes_[node];
  if (n.g > n.lmc) {
    update_lmc(node);
    rewire_neighbors(node);
  }
  nodes_[node].g = nodes_[node].lmc;
}

}  // namespace replan::planners
