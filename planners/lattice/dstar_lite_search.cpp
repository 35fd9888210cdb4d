#include "planners/lattice/dstar_lite_search.h"

#include <algorithm>

namespace replan::planners {
namespace {

constexpr double infinity = Lattice::unreachable;

}  // namespace

DStarLiteSearch::DStarLiteSearch(Lattice& lattice)
    : lattice_(lattice),
      g_(lattice.vertex_count(), infinity),
      rhs_(lattice.vertex_count(), infinity),
      queued_key_(lattice.vertex_count()),
      in_queue_(lattice.vertex_count(), false),
      last_robot_(lattice.point(lattice.robot())),
      is_pending_(lattice.vertex_count(), false) {
  rhs_[lattice_.goal()] = 0;
  queue(lattice_.goal(), key_of(lattice_.goal()));
}

double DStarLiteSearch::heuristic(Vertex v) const {
  // Euclidean: no edge is shorter than the straight line, so it is consistent.
  return geometry::distance(lattice_.point(lattice_.robot()), lattice_.point(v));
}

DStarLiteSearch::Key DStarLiteSearch::key_of(Vertex v) const {
  const double best = std::min(g_[v], rhs_[v]);
  return {best + heuristic(v) + key_modifier_, best};
}

void DStarLiteSearch::queue(Vertex v, Key key) {
  queued_key_[v] = key;
  in_queue_[v] = true;
  queue_.push({key, v});
}

DStarLiteSearch::Key DStarLiteSearch::top_key() {
  while (!queue_.empty()) {
    const Entry& top = queue_.top();
    if (in_queue_[top.vertex] && queued_key_[top.vertex] == top.key) return top.key;
    queue_.pop();
  }
  return {infinity, infinity};
}

void DStarLiteSearch::update_vertex(Vertex u, const geometry::CollisionChecker& known) {
  if (u != lattice_.goal()) {
    double best = infinity;
    lattice_.neighbours(u, scratch_);
    for (const Vertex s : scratch_) {
      if (g_[s] == infinity) continue;
      best = std::min(best, lattice_.cost(u, s, known) + g_[s]);
    }
    rhs_[u] = best;
  }
  in_queue_[u] = false;
  if (g_[u] != rhs_[u]) queue(u, key_of(u));
}

void DStarLiteSearch::mark_pending(const std::vector<Vertex>& vertices) {
  for (const Vertex v : vertices) {
    if (is_pending_[v]) continue;
    is_pending_[v] = true;
    pending_.push_back(v);
  }
}

void DStarLiteSearch::apply(const WorldChanges& changes, double robot_half_size) {
  if (!changes.empty()) mark_pending(lattice_.invalidate(changes, robot_half_size));
}

void DStarLiteSearch::move_robot(geometry::Point robot) {
  const std::vector<Vertex> touched = lattice_.set_robot(robot);
  if (touched.empty()) return;
  key_modifier_ += geometry::distance(last_robot_, robot);
  last_robot_ = robot;
  mark_pending(touched);
}

bool DStarLiteSearch::compute(const geometry::CollisionChecker& known, const Budget& budget) {
  const Vertex robot = lattice_.robot();
  while (!pending_.empty()) {
    if (budget.exhausted()) return false;
    const Vertex v = pending_.back();
    pending_.pop_back();
    is_pending_[v] = false;
    update_vertex(v, known);
  }
  std::vector<Vertex> predecessors;
  while (top_key() < key_of(robot) || rhs_[robot] != g_[robot]) {
    if (budget.exhausted()) return false;
    const Key old_key = top_key();
    const Vertex u = queue_.top().vertex;
    queue_.pop();
    in_queue_[u] = false;
    const Key new_key = key_of(u);
    if (old_key < new_key) {
      queue(u, new_key);
      continue;
    }
    lattice_.neighbours(u, predecessors);  // the lattice is undirected
    if (g_[u] > rhs_[u]) {
      g_[u] = rhs_[u];
    } else {
      g_[u] = infinity;
      update_vertex(u, known);
    }
    for (const Vertex s : predecessors) update_vertex(s, known);
  }
  return true;
}

std::vector<DStarLiteSearch::Vertex> DStarLiteSearch::path(const geometry::CollisionChecker& known) {
  std::vector<Vertex> vertices{lattice_.robot()};
  std::vector<bool> visited(lattice_.vertex_count(), false);
  visited[lattice_.robot()] = true;
  std::vector<Vertex> next;
  while (vertices.back() != lattice_.goal()) {
    lattice_.neighbours(vertices.back(), next);
    Vertex best = vertices.back();
    double best_cost = infinity;
    for (const Vertex s : next) {
      if (visited[s] || g_[s] == infinity) continue;
      const double through = lattice_.cost(vertices.back(), s, known) + g_[s];
      if (through < best_cost) {
        best = s;
        best_cost = through;
      }
    }
    // Only when the search was not finished: no way on.
    if (best_cost == infinity) return {};
    visited[best] = true;
    vertices.push_back(best);
  }
  return vertices;
}

}  // namespace replan::planners
