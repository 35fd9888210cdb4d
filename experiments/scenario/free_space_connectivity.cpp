#include "experiments/scenario/free_space_connectivity.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "geometry/exact/box_ops.h"

namespace replan::experiments {

namespace {

using geometry::Box;
using geometry::Point;

// The sorted distinct coordinates of the sides along one axis. A coordinate c at index i
// is piece 2i; the open interval between indices i and i+1 is piece 2i+1.
class Axis {
 public:
  explicit Axis(std::vector<double> sides) : sides_(std::move(sides)) {
    std::ranges::sort(sides_);
    sides_.erase(std::unique(sides_.begin(), sides_.end()), sides_.end());
  }

  std::size_t pieces() const { return 2 * sides_.size() - 1; }

  // The piece holding `value`, which lies within [front, back].
  std::size_t piece_of(double value) const {
    const auto at = std::ranges::lower_bound(sides_, value);
    const auto index = static_cast<std::size_t>(at - sides_.begin());
    return *at == value ? 2 * index : 2 * index - 1;
  }

  std::size_t piece_of_side(double side) const {
    return 2 * static_cast<std::size_t>(std::ranges::lower_bound(sides_, side) - sides_.begin());
  }

 private:
  std::vector<double> sides_;
};

}  // namespace

bool centre_is_free(const geometry::Map& map, Point centre) {
  const Box room = geometry::deflate(map.bounds, map.robot_half_size);
  if (!(room.min.x < centre.x && centre.x < room.max.x && room.min.y < centre.y && centre.y < room.max.y)) {
    return false;
  }
  return std::ranges::none_of(map.obstacles, [&](const geometry::Obstacle& obstacle) {
    return geometry::contains(geometry::inflate(obstacle.box, map.robot_half_size), centre);
  });
}

bool free_space_connects(const geometry::Map& map, Point from, Point to) {
  if (!centre_is_free(map, from) || !centre_is_free(map, to)) return false;
  const Box room = geometry::deflate(map.bounds, map.robot_half_size);
  std::vector<Box> blocks;
  std::vector<double> xs{room.min.x, room.max.x}, ys{room.min.y, room.max.y};
  for (const geometry::Obstacle& obstacle : map.obstacles) {
    const Box box = geometry::inflate(obstacle.box, map.robot_half_size);
    // Only the part inside the room matters; clamping keeps every side within the axes.
    const Box clipped{{std::max(box.min.x, room.min.x), std::max(box.min.y, room.min.y)},
                      {std::min(box.max.x, room.max.x), std::min(box.max.y, room.max.y)}};
    if (clipped.min.x > clipped.max.x || clipped.min.y > clipped.max.y) continue;
    blocks.push_back(clipped);
    xs.insert(xs.end(), {clipped.min.x, clipped.max.x});
    ys.insert(ys.end(), {clipped.min.y, clipped.max.y});
  }
  const Axis x_axis(std::move(xs)), y_axis(std::move(ys));
  const std::size_t width = x_axis.pieces(), height = y_axis.pieces();
  // Blocked pieces by a two-dimensional difference array: each closed rectangle covers the
  // pieces from its min side to its max side inclusive.
  std::vector<std::int32_t> cover((width + 1) * (height + 1), 0);
  const auto at = [width](std::size_t x, std::size_t y) { return y * (width + 1) + x; };
  for (const Box& block : blocks) {
    const std::size_t x0 = x_axis.piece_of_side(block.min.x), x1 = x_axis.piece_of_side(block.max.x) + 1;
    const std::size_t y0 = y_axis.piece_of_side(block.min.y), y1 = y_axis.piece_of_side(block.max.y) + 1;
    ++cover[at(x0, y0)];
    --cover[at(x1, y0)];
    --cover[at(x0, y1)];
    ++cover[at(x1, y1)];
  }
  std::vector<std::uint8_t> state(width * height, 0);  // 0 free and unseen, 1 blocked or seen
  for (std::size_t y = 0; y < height; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      if (x > 0) cover[at(x, y)] += cover[at(x - 1, y)];
      if (y > 0) cover[at(x, y)] += cover[at(x, y - 1)];
      if (x > 0 && y > 0) cover[at(x, y)] -= cover[at(x - 1, y - 1)];
      // The room's own sides (the first and last piece of each axis) are outside the open room.
      const bool on_room_side = x == 0 || y == 0 || x + 1 == width || y + 1 == height;
      if (cover[at(x, y)] > 0 || on_room_side) state[y * width + x] = 1;
    }
  }
  const std::size_t start = y_axis.piece_of(from.y) * width + x_axis.piece_of(from.x);
  const std::size_t goal = y_axis.piece_of(to.y) * width + x_axis.piece_of(to.x);
  // A free vertex has all four edges around it free (a closed rectangle holding an edge
  // holds its ends), so joining neighbours along the axes loses no connection.
  std::vector<std::size_t> frontier{start};
  state[start] = 1;
  while (!frontier.empty()) {
    const std::size_t piece = frontier.back();
    frontier.pop_back();
    if (piece == goal) return true;
    const std::size_t x = piece % width, y = piece / width;
    for (const std::size_t next : {x > 0 ? piece - 1 : piece, x + 1 < width ? piece + 1 : piece,
                                   y > 0 ? piece - width : piece, y + 1 < height ? piece + width : piece}) {
      if (state[next] == 0) {
        state[next] = 1;
        frontier.push_back(next);
      }
    }
  }
  return false;
}

}  // namespace replan::experiments
