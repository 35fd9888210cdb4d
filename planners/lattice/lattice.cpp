#include "planners/lattice/lattice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/exact/box_ops.h"

namespace replan::planners {
namespace {

// The four edges each lattice point keeps, as (column, row) steps; the other four of its
// eight are kept by the neighbour they lead to.
constexpr int forward_steps[4][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}};

std::size_t points_along(double length, double cell_size) {
  return static_cast<std::size_t>(std::floor(length / cell_size)) + 1;
}

// The first lattice index of a block of `block` points around `value`, clamped so that the
// block lies in the lattice.
std::size_t block_start(double value, double origin, double cell_size, std::size_t count, int block) {
  const double cell = std::floor((value - origin) / cell_size) - (block / 2 - 1);
  const double last = static_cast<double>(count) - block;
  if (!(cell > 0) || last <= 0) return 0;
  return static_cast<std::size_t>(std::min(cell, last));
}

// The lattice indices whose points may end an edge meeting [low, high]: one cell beyond.
std::pair<std::size_t, std::size_t> index_range(double low, double high, double origin, double cell_size,
                                                std::size_t count) {
  const double first = std::floor((low - origin) / cell_size) - 1;
  const double last = std::ceil((high - origin) / cell_size) + 1;
  const double top = static_cast<double>(count) - 1;
  return {static_cast<std::size_t>(std::clamp(first, 0.0, top)), static_cast<std::size_t>(std::clamp(last, 0.0, top))};
}

}  // namespace

Lattice::Lattice(const geometry::Box& bounds, double cell_size, geometry::ObstacleScope scope, geometry::Point robot,
                 geometry::Point goal)
    : bounds_(bounds),
      cell_size_(cell_size),
      scope_(scope),
      columns_(points_along(bounds.width(), cell_size)),
      rows_(points_along(bounds.height(), cell_size)) {
  if (!(cell_size > 0) || columns_ < 2 || rows_ < 2) {
    throw std::invalid_argument("lattice: a cell size of " + std::to_string(cell_size) +
                                " leaves fewer than 2 x 2 points on the map");
  }
  lattice_edges_.assign(lattice_size() * 4, EdgeState::unknown);
  robot_ = make_anchor(robot);
  goal_ = make_anchor(goal);
}

geometry::Point Lattice::point(Vertex v) const {
  if (v == robot()) return robot_.at;
  if (v == goal()) return goal_.at;
  return {bounds_.min.x + static_cast<double>(v % columns_) * cell_size_,
          bounds_.min.y + static_cast<double>(v / columns_) * cell_size_};
}

Lattice::Anchor Lattice::make_anchor(geometry::Point at) const {
  Anchor anchor{at,
                block_start(at.x, bounds_.min.x, cell_size_, columns_, block),
                block_start(at.y, bounds_.min.y, cell_size_, rows_, block),
                {}};
  const std::size_t width = std::min<std::size_t>(block, columns_);
  const std::size_t height = std::min<std::size_t>(block, rows_);
  anchor.edges.assign(width * height, EdgeState::unknown);
  return anchor;
}

int Lattice::block_index(const Anchor& anchor, Vertex v) const {
  const std::size_t column = v % columns_;
  const std::size_t row = v / columns_;
  const std::size_t width = std::min<std::size_t>(block, columns_);
  const std::size_t height = std::min<std::size_t>(block, rows_);
  if (column < anchor.first_column || column >= anchor.first_column + width || row < anchor.first_row ||
      row >= anchor.first_row + height) {
    return -1;
  }
  return static_cast<int>((row - anchor.first_row) * width + (column - anchor.first_column));
}

Lattice::Vertex Lattice::block_vertex(const Anchor& anchor, int index) const {
  const std::size_t width = std::min<std::size_t>(block, columns_);
  const auto i = static_cast<std::size_t>(index);
  return lattice_vertex(anchor.first_column + i % width, anchor.first_row + i / width);
}

void Lattice::append_block(const Anchor& anchor, std::vector<Vertex>& out) const {
  for (int i = 0; i < static_cast<int>(anchor.edges.size()); ++i) out.push_back(block_vertex(anchor, i));
}

void Lattice::neighbours(Vertex v, std::vector<Vertex>& out) const {
  out.clear();
  if (v == robot() || v == goal()) {
    append_block(v == robot() ? robot_ : goal_, out);
    out.push_back(v == robot() ? goal() : robot());
    return;
  }
  const auto column = static_cast<long>(v % columns_);
  const auto row = static_cast<long>(v / columns_);
  for (long dy = -1; dy <= 1; ++dy) {
    for (long dx = -1; dx <= 1; ++dx) {
      const long c = column + dx;
      const long r = row + dy;
      if ((dx == 0 && dy == 0) || c < 0 || r < 0 || c >= static_cast<long>(columns_) || r >= static_cast<long>(rows_)) {
        continue;
      }
      out.push_back(lattice_vertex(static_cast<std::size_t>(c), static_cast<std::size_t>(r)));
    }
  }
  if (block_index(robot_, v) >= 0) out.push_back(robot());
  if (block_index(goal_, v) >= 0) out.push_back(goal());
}

Lattice::EdgeState& Lattice::state_of(Vertex u, Vertex v) {
  if (u > v) std::swap(u, v);
  if (u >= robot()) return anchors_edge_;
  if (v >= robot()) {
    Anchor& anchor = v == robot() ? robot_ : goal_;
    const int index = block_index(anchor, u);
    if (index < 0) throw std::logic_error("lattice: an anchor edge to a point outside its block");
    return anchor.edges[static_cast<std::size_t>(index)];
  }
  const long dx = static_cast<long>(v % columns_) - static_cast<long>(u % columns_);
  const long dy = static_cast<long>(v / columns_) - static_cast<long>(u / columns_);
  // u < v, so the edge runs forward from u: to the right on its row, or down.
  for (int direction = 0; direction < 4; ++direction) {
    if (forward_steps[direction][0] == dx && forward_steps[direction][1] == dy) {
      return lattice_edges_[static_cast<std::size_t>(u) * 4 + static_cast<std::size_t>(direction)];
    }
  }
  throw std::logic_error("lattice: the two points are not neighbours");
}

double Lattice::cost(Vertex u, Vertex v, const geometry::CollisionChecker& known) {
  EdgeState& state = state_of(u, v);
  const geometry::Segment segment{point(u), point(v)};
  if (state == EdgeState::unknown) state = known.is_free(segment, scope_) ? EdgeState::free : EdgeState::blocked;
  return state == EdgeState::free ? geometry::distance(segment.source, segment.target) : unreachable;
}

std::vector<Lattice::Vertex> Lattice::invalidate(const WorldChanges& changes, double robot_half_size) {
  // (inflated box, the state it makes doubtful): a box where something now is casts doubt
  // on free edges, one where a moving obstacle was on blocked edges.
  std::vector<std::pair<geometry::Box, EdgeState>> doubts;
  for (const geometry::Obstacle& obstacle : changes.appeared) {
    doubts.push_back({geometry::inflate(obstacle.box, robot_half_size), EdgeState::free});
  }
  if (scope_ == geometry::ObstacleScope::static_and_moving) {
    for (const MovedObstacle& moved : changes.moved) {
      doubts.push_back({geometry::inflate(moved.after, robot_half_size), EdgeState::free});
      doubts.push_back({geometry::inflate(moved.before, robot_half_size), EdgeState::blocked});
    }
  }
  std::vector<Vertex> touched;
  std::vector<bool> listed(vertex_count(), false);
  const auto forget = [&](EdgeState& state, Vertex u, Vertex v, const geometry::Box& box, EdgeState doubtful) {
    if (state != doubtful || !geometry::overlaps(geometry::bounding_box({point(u), point(v)}), box)) return;
    state = EdgeState::unknown;
    for (const Vertex end : {u, v}) {
      if (!listed[end]) touched.push_back(end);
      listed[end] = true;
    }
  };
  for (const auto& [box, doubtful] : doubts) {
    const auto [first_column, last_column] = index_range(box.min.x, box.max.x, bounds_.min.x, cell_size_, columns_);
    const auto [first_row, last_row] = index_range(box.min.y, box.max.y, bounds_.min.y, cell_size_, rows_);
    for (std::size_t row = first_row; row <= last_row; ++row) {
      for (std::size_t column = first_column; column <= last_column; ++column) {
        const Vertex u = lattice_vertex(column, row);
        for (int direction = 0; direction < 4; ++direction) {
          const long c = static_cast<long>(column) + forward_steps[direction][0];
          const std::size_t r = row + static_cast<std::size_t>(forward_steps[direction][1]);
          if (c < 0 || c >= static_cast<long>(columns_) || r >= rows_) continue;
          forget(lattice_edges_[static_cast<std::size_t>(u) * 4 + static_cast<std::size_t>(direction)], u,
                 lattice_vertex(static_cast<std::size_t>(c), r), box, doubtful);
        }
      }
    }
    for (Anchor* anchor : {&robot_, &goal_}) {
      const Vertex end = anchor == &robot_ ? robot() : goal();
      for (int i = 0; i < static_cast<int>(anchor->edges.size()); ++i) {
        forget(anchor->edges[static_cast<std::size_t>(i)], end, block_vertex(*anchor, i), box, doubtful);
      }
    }
    forget(anchors_edge_, robot(), goal(), box, doubtful);
  }
  return touched;
}

std::vector<Lattice::Vertex> Lattice::set_robot(geometry::Point robot_at) {
  if (robot_at == robot_.at) return {};
  std::vector<Vertex> touched{robot()};
  append_block(robot_, touched);
  robot_ = make_anchor(robot_at);
  append_block(robot_, touched);
  touched.push_back(goal());
  anchors_edge_ = EdgeState::unknown;
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  return touched;
}

}  // namespace replan::planners
