#include "planners/rrt/retraction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "geometry/exact/box_ops.h"
#include "planners/core/path.h"

namespace replan::planners {
namespace {

double outward(double face, double direction) {
  return face + direction * retraction_margin * std::max(1.0, std::abs(face));
}

bool inside_open(const geometry::Box& box, geometry::Point p) {
  return box.min.x < p.x && p.x < box.max.x && box.min.y < p.y && p.y < box.max.y;
}

// The box's boundary as a loop, clockwise on the screen (y down) from its top-left
// corner: the top edge, the right, the bottom, the left.
class Perimeter {
 public:
  explicit Perimeter(const geometry::Box& box) : box_(box) {}

  double length() const { return 2 * (box_.width() + box_.height()); }
  // Where along the loop the boundary point nearest to `p` lies.
  double position(geometry::Point p) const {
    const double x = std::clamp(p.x, box_.min.x, box_.max.x);
    const double y = std::clamp(p.y, box_.min.y, box_.max.y);
    const std::array<double, 4> to_edge{std::abs(y - box_.min.y), std::abs(x - box_.max.x), std::abs(y - box_.max.y),
                                        std::abs(x - box_.min.x)};
    const auto edge = std::min_element(to_edge.begin(), to_edge.end()) - to_edge.begin();
    const double w = box_.width();
    const double h = box_.height();
    if (edge == 0) return x - box_.min.x;
    if (edge == 1) return w + (y - box_.min.y);
    if (edge == 2) return w + h + (box_.max.x - x);
    return 2 * w + h + (box_.max.y - y);
  }
  // Corner k (0 top-left, 1 top-right, 2 bottom-right, 3 bottom-left): its position on
  // the loop, and the point diagonally just outside it.
  double corner_position(int k) const {
    const double w = box_.width();
    const double h = box_.height();
    const std::array<double, 4> positions{0, w, w + h, 2 * w + h};
    return positions[static_cast<std::size_t>(k)];
  }
  geometry::Point outside_corner(int k) const {
    const bool right = k == 1 || k == 2;
    const bool bottom = k == 2 || k == 3;
    return {right ? outward(box_.max.x, 1) : outward(box_.min.x, -1),
            bottom ? outward(box_.max.y, 1) : outward(box_.min.y, -1)};
  }

 private:
  geometry::Box box_;
};

// The boundary point closest to `sample`, just outside the box; nullopt if it is outside
// the free bounds (a sample inside the box then takes the nearest face that is not).
std::optional<geometry::Point> closest_outside(const geometry::Box& box, geometry::Point sample,
                                               const geometry::Box& free_bounds) {
  if (!geometry::contains(box, sample)) {
    geometry::Point p{std::clamp(sample.x, box.min.x, box.max.x), std::clamp(sample.y, box.min.y, box.max.y)};
    if (sample.x < box.min.x) p.x = outward(box.min.x, -1);
    if (sample.x > box.max.x) p.x = outward(box.max.x, 1);
    if (sample.y < box.min.y) p.y = outward(box.min.y, -1);
    if (sample.y > box.max.y) p.y = outward(box.max.y, 1);
    if (!inside_open(free_bounds, p)) return std::nullopt;
    return p;
  }
  const std::array<geometry::Point, 4> faces{
      geometry::Point{sample.x, outward(box.min.y, -1)}, geometry::Point{outward(box.max.x, 1), sample.y},
      geometry::Point{sample.x, outward(box.max.y, 1)}, geometry::Point{outward(box.min.x, -1), sample.y}};
  std::optional<geometry::Point> nearest;
  for (const geometry::Point face : faces) {
    if (!inside_open(free_bounds, face)) continue;
    if (!nearest || distance(sample, face) < distance(sample, *nearest)) nearest = face;
  }
  return nearest;
}

}  // namespace

std::vector<geometry::Point> retraction_path(const geometry::Box& box, geometry::Point contact, geometry::Point sample,
                                             const geometry::Box& free_bounds) {
  const std::optional<geometry::Point> end = closest_outside(box, sample, free_bounds);
  if (!end) return {};
  const Perimeter perimeter(box);
  const double loop = perimeter.length();
  const double from = perimeter.position(contact);
  double forward = perimeter.position(*end) - from;
  if (forward < 0) forward += loop;
  // The corners passed each way, nearest first; a way is closed if it leaves the map.
  std::vector<geometry::Point> ways[2];
  bool open[2] = {true, true};
  std::vector<std::pair<double, int>> ahead[2];
  for (int k = 0; k < 4; ++k) {
    double along = perimeter.corner_position(k) - from;
    if (along < 0) along += loop;
    if (along > 0 && along < forward) ahead[0].push_back({along, k});
    const double back = along == 0 ? 0 : loop - along;
    if (back > 0 && back < loop - forward) ahead[1].push_back({back, k});
  }
  for (int way = 0; way < 2; ++way) {
    std::sort(ahead[way].begin(), ahead[way].end());
    for (const auto& [along, k] : ahead[way]) {
      const geometry::Point corner = perimeter.outside_corner(k);
      open[way] = open[way] && inside_open(free_bounds, corner);
      ways[way].push_back(corner);
    }
    ways[way].push_back(*end);
  }
  const int shorter = forward <= loop - forward ? 0 : 1;
  if (open[shorter]) return ways[shorter];
  if (open[1 - shorter]) return ways[1 - shorter];
  return {};
}

}  // namespace replan::planners
