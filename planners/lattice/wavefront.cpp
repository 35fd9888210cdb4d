#include "planners/lattice/wavefront.h"

#include <algorithm>
#include <cmath>

namespace replan::planners {

Wavefront::Wavefront(Lattice& lattice) : lattice_(lattice) { restart(); }

void Wavefront::restart() {
  distance_.assign(lattice_.vertex_count(), Lattice::unreachable);
  settled_.assign(lattice_.vertex_count(), false);
  queue_ = {};
  distance_[lattice_.goal()] = 0;
  queue_.push({0, lattice_.goal()});
  robot_current_ = false;
}

void Wavefront::robot_moved() { robot_current_ = false; }

bool Wavefront::joins_robot_to_goal() const {
  const geometry::Point robot = lattice_.point(lattice_.robot());
  const geometry::Point goal = lattice_.point(lattice_.goal());
  const double reach = 2 * lattice_.cell_size();
  return std::abs(robot.x - goal.x) <= reach && std::abs(robot.y - goal.y) <= reach;
}

void Wavefront::relax_robot_from(Vertex v, const geometry::CollisionChecker& known) {
  const Vertex robot = lattice_.robot();
  if (v == lattice_.goal() && !joins_robot_to_goal()) return;
  distance_[robot] = std::min(distance_[robot], lattice_.cost(v, robot, known) + distance_[v]);
}

bool Wavefront::reach_robot(const geometry::CollisionChecker& known, const Budget& budget) {
  const Vertex robot = lattice_.robot();
  if (!robot_current_) {
    distance_[robot] = Lattice::unreachable;
    std::vector<Vertex> around;
    lattice_.neighbours(robot, around);
    for (const Vertex v : around) {
      if (settled_[v]) relax_robot_from(v, known);
    }
    robot_current_ = true;
  }
  while (!queue_.empty()) {
    const auto [distance, u] = queue_.top();
    // No vertex still to settle can give the robot less.
    if (distance >= distance_[robot]) return true;
    if (budget.exhausted()) return false;
    queue_.pop();
    if (settled_[u] || distance != distance_[u]) continue;
    settled_[u] = true;
    lattice_.neighbours(u, scratch_);
    for (const Vertex s : scratch_) {
      if (s == robot) {
        relax_robot_from(u, known);
        continue;
      }
      if (settled_[s]) continue;
      const double through = distance + lattice_.cost(u, s, known);
      if (through < distance_[s]) {
        distance_[s] = through;
        queue_.push({through, s});
      }
    }
  }
  return true;
}

}  // namespace replan::planners
