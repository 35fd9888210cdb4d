#include "geometry/collision/penetration.h"

#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "geometry/exact/box_ops.h"
#include "geometry/exact/contact.h"

namespace replan::geometry {

namespace {

using Rational = CGAL::Exact_rational;

struct RationalBox {
  Rational min_x, min_y, max_x, max_y;
};

// a + b t, for t in [0, 1] along the segment.
struct Linear {
  Rational a, b;
  Rational at(const Rational& t) const { return a + b * t; }
};

// The four signed distances of the segment's point at t to the box's sides, positive inside.
std::array<Linear, 4> inside_distances(const Segment& s, const RationalBox& box) {
  const Rational sx(s.source.x), sy(s.source.y);
  const Rational dx = Rational(s.target.x) - sx, dy = Rational(s.target.y) - sy;
  return {Linear{sx - box.min_x, dx}, Linear{box.max_x - sx, -dx}, Linear{sy - box.min_y, dy},
          Linear{box.max_y - sy, -dy}};
}

Rational minimum_at(const std::array<Linear, 4>& lines, const Rational& t) {
  Rational least = lines[0].at(t);
  for (std::size_t i = 1; i < lines.size(); ++i) least = std::min(least, lines[i].at(t));
  return least;
}

// max over t in [0, 1] of min_i lines[i](t): at an end or where two lines cross.
Rational depth_inside(const Segment& s, const RationalBox& box) {
  const auto lines = inside_distances(s, box);
  Rational deepest = std::max(minimum_at(lines, Rational(0)), minimum_at(lines, Rational(1)));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      if (lines[i].b == lines[j].b) continue;
      const Rational t((lines[j].a - lines[i].a) / (lines[i].b - lines[j].b));
      if (t > 0 && t < 1) deepest = std::max(deepest, minimum_at(lines, t));
    }
  }
  return deepest;
}

// max over t of the distance outside the box, max_i -lines[i](t): convex, so at an end.
Rational depth_outside(const Segment& s, const RationalBox& box) {
  const auto lines = inside_distances(s, box);
  return std::max(Rational(-minimum_at(lines, Rational(0))), Rational(-minimum_at(lines, Rational(1))));
}

}  // namespace

struct PenetrationChecker::ExactBoxes {
  std::vector<RationalBox> obstacles;  // inflated exactly, id == index
  RationalBox free_bounds;             // the map shrunk exactly; the robot's centre must stay inside, open
};

namespace {

// A rational has no infinity: a map or segment beyond the doubles' range is refused.
void require_finite(const Box& box, const char* what) {
  if (!std::isfinite(box.min.x) || !std::isfinite(box.min.y) || !std::isfinite(box.max.x) ||
      !std::isfinite(box.max.y)) {
    throw std::invalid_argument(std::string("penetration: ") + what + " has a coordinate that is not finite");
  }
}

}  // namespace

PenetrationChecker::PenetrationChecker(const Map& map) : exact_(std::make_unique<ExactBoxes>()) {
  if (!std::isfinite(map.robot_half_size))
    throw std::invalid_argument("penetration: the robot half-size is not finite");
  require_finite(map.bounds, "the map's bounds");
  for (const Obstacle& obstacle : map.obstacles) require_finite(obstacle.box, "an obstacle");
  const Rational r(map.robot_half_size);
  for (const Obstacle& obstacle : map.obstacles) {
    hulls_.push_back(inflate(obstacle.box, map.robot_half_size));
    const Box& b = obstacle.box;
    exact_->obstacles.push_back(
        {Rational(b.min.x) - r, Rational(b.min.y) - r, Rational(b.max.x) + r, Rational(b.max.y) + r});
  }
  const Box& m = map.bounds;
  exact_->free_bounds = {Rational(m.min.x) + r, Rational(m.min.y) + r, Rational(m.max.x) - r, Rational(m.max.y) - r};
}

PenetrationChecker::~PenetrationChecker() = default;

std::vector<Penetration> PenetrationChecker::penetrations(const Segment& segment) const {
  std::vector<Penetration> met;
  const Box reach = bounding_box(segment);
  require_finite(reach, "the segment");
  for (std::size_t id = 0; id < hulls_.size(); ++id) {
    if (!overlaps(hulls_[id], reach)) continue;
    const Rational depth = depth_inside(segment, exact_->obstacles[id]);
    if (depth >= 0) met.push_back({static_cast<ObstacleId>(id), CGAL::to_double(depth)});
  }
  const Rational outside = depth_outside(segment, exact_->free_bounds);
  if (outside >= 0) met.push_back({map_boundary_id, CGAL::to_double(outside)});
  return met;
}

}  // namespace replan::geometry
