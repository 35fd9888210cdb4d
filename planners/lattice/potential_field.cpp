#include "planners/lattice/potential_field.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "planners/core/parameter_table.h"
#include "planners/core/post_process.h"
#include "planners/lattice/cell_size_parameter.h"
#include "planners/lattice/last_free_path.h"

namespace replan::planners {
namespace {

const ParameterTable<PotentialFieldParameters>& potential_field_parameter_table() {
  using Table = ParameterTable<PotentialFieldParameters>;
  static const Table table({
      cell_size_parameter<PotentialFieldParameters>(),
      Table::number(
          "influence_distance", 0, 400, [](auto& s) -> auto& { return s.influence_distance; },
          "Khatib's rho0 in map units, how far from a moving obstacle's inflated box its repulsion reaches (0 turns "
          "it off): 30, three robot widths, felt two to three ticks before a contact at the top closing speed on the "
          "thesis's maps (11.6 units a tick); over 10 runs of the dynamic maps 1 and 2 it raised the runs without "
          "contact from 60 and 0 % (at 0) to 100 and 60 %, while 60 doubled the time to goal and gained nothing"),
      Table::number(
          "repulsion", 0, 100, [](auto& s) -> auto& { return s.repulsion; },
          "strength of the repulsion: at half the influence distance an obstacle weighs as much as this many "
          "influence distances of detour; 1, so a detour round an obstacle is taken when it is shorter than that"),
  });
  return table;
}

double distance_to_box(geometry::Point p, const geometry::Box& box) {
  const double dx = std::max({box.min.x - p.x, 0.0, p.x - box.max.x});
  const double dy = std::max({box.min.y - p.y, 0.0, p.y - box.max.y});
  return std::hypot(dx, dy);
}

// The path up to the first of its segments `known` finds blocked.
Path free_prefix(const Path& path, const geometry::CollisionChecker& known) {
  std::vector<geometry::Point> kept{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!known.is_free(geometry::Segment{kept.back(), path.waypoints()[i]})) break;
    kept.push_back(path.waypoints()[i]);
  }
  return Path(std::move(kept));
}

}  // namespace

PotentialField::PotentialField(PlannerSetup, const PotentialFieldParameters& parameters) : parameters_(parameters) {}

double PotentialField::repulsion_at(geometry::Point p, const geometry::CollisionChecker& known) const {
  const double reach = parameters_.influence_distance;
  double sum = 0;
  for (const geometry::IndexedBox& obstacle : known.moving_obstacles().boxes()) {
    const double rho = distance_to_box(p, obstacle.box);
    if (rho >= reach) continue;
    if (rho == 0) return Lattice::unreachable;
    const double closeness = reach / rho - 1;
    sum += parameters_.repulsion * reach * closeness * closeness;
  }
  return sum;
}

std::vector<geometry::Point> PotentialField::descend(const geometry::CollisionChecker& known) {
  Lattice& lattice = *lattice_;
  const auto summed = [&](Lattice::Vertex v) { return wave_->potential(v) + repulsion_at(lattice.point(v), known); };
  std::vector<Lattice::Vertex> vertices{lattice.robot()};
  std::vector<bool> visited(lattice.vertex_count(), false);
  visited[lattice.robot()] = true;
  std::vector<Lattice::Vertex> around;
  double here = summed(lattice.robot());
  while (vertices.back() != lattice.goal()) {
    const Lattice::Vertex u = vertices.back();
    lattice.neighbours(u, around);
    std::optional<Lattice::Vertex> best;
    double best_slope = 0;
    double best_potential = here;
    for (const Lattice::Vertex s : around) {
      if (visited[s] || wave_->potential(s) == Lattice::unreachable) continue;
      const double cost = lattice.cost(u, s, known);
      if (cost == Lattice::unreachable) continue;
      if (s == lattice.goal()) {
        if (u == lattice.robot() && !wave_->joins_robot_to_goal()) continue;
        best = s;
        break;
      }
      const double there = summed(s);
      // Standing on a repulsive obstacle's box, any way to lower ground will do.
      const bool descends = here == Lattice::unreachable
                                ? there < best_potential
                                : cost > 0 && there < here && (here - there) / cost > best_slope;
      if (!descends) continue;
      best = s;
      best_potential = there;
      if (here != Lattice::unreachable) best_slope = (here - there) / cost;
    }
    if (!best) break;  // a local minimum, made by moving obstacles
    visited[*best] = true;
    vertices.push_back(*best);
    here = *best == lattice.goal() ? 0 : best_potential;
  }
  std::vector<geometry::Point> points;
  for (const Lattice::Vertex v : vertices) points.push_back(lattice.point(v));
  return points;
}

void PotentialField::plan(const PlanningContext& context, const Budget& budget) {
  if (!wave_ || context.goal != goal_) {
    wave_.reset();
    lattice_.emplace(context.known.map_bounds(), parameters_.cell_size, geometry::ObstacleScope::static_only,
                     context.robot, context.goal);
    wave_.emplace(*lattice_);
    goal_ = context.goal;
    path_.clear();
    ++restarts_;
  }
  if (!lattice_->invalidate(context.changes, context.known.robot_half_size()).empty()) wave_->restart();
  if (!lattice_->set_robot(context.robot).empty()) wave_->robot_moved();
  if (!wave_->reach_robot(context.known, budget)) {
    path_ = last_free_path(path_, context);
    return;
  }
  descended_.clear();
  if (wave_->potential(lattice_->robot()) != Lattice::unreachable) descended_ = descend(context.known);
  path_ = descended_.size() < 2 ? Path({context.robot}) : free_prefix(shorten(context.known), context.known);
}

Path PotentialField::shorten(const geometry::CollisionChecker& known) const {
  // A shortcut would cut the detour the repulsion made: the descent is kept as it is up to
  // its last point within an obstacle's influence.
  std::size_t last_repelled = 0;
  for (std::size_t i = 0; i < descended_.size(); ++i) {
    if (repulsion_at(descended_[i], known) > 0) last_repelled = i;
  }
  const auto tail_start = descended_.begin() + static_cast<std::ptrdiff_t>(last_repelled);
  const Path tail = post_process(Path(std::vector<geometry::Point>(tail_start, descended_.end())), known);
  std::vector<geometry::Point> points(descended_.begin(), tail_start);
  points.insert(points.end(), tail.waypoints().begin(), tail.waypoints().end());
  return Path(std::move(points));
}

void PotentialField::append_tree_edges(std::vector<geometry::Segment>& out) const {
  for (std::size_t i = 1; i < descended_.size(); ++i) out.push_back({descended_[i - 1], descended_[i]});
}

PlannerDescription potential_field_description() {
  return {"potential-field",
          "a potential-field navigator: steepest descent of the wavefront navigation function of the static known "
          "world (no local minima there) plus Khatib's repulsion from moving obstacles, shortened by the thesis's "
          "post-processing",
          potential_field_parameter_table().declarations(),
          planner_factory<PotentialField>(potential_field_parameter_table()),
          "J. Barraquand and J.-C. Latombe, \"Robot motion planning: a distributed representation approach\", "
          "IJRR 10(6), 1991; O. Khatib, \"Real-time obstacle avoidance for manipulators and mobile robots\", IJRR "
          "5(1), 1986"};
}

}  // namespace replan::planners
