#include "planners/safety/predicted_contact.h"

#include <algorithm>
#include <limits>

#include "geometry/exact/swept_contact.h"

namespace replan::planners {
namespace {

geometry::Box bounding_box(const std::vector<geometry::Point>& points) {
  geometry::Box box{points.front(), points.front()};
  for (const geometry::Point& p : points) {
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y)};
  }
  return box;
}

// A quick reject only: the obstacle's swept box grown by the margin (or the growth of a
// reach) and one unit more, far above the rounding of the sums, so that a rejected
// obstacle cannot touch.
bool may_meet(const geometry::Box& robot, const geometry::Box& start, geometry::Point displacement, double margin) {
  const double grow = margin + 1;
  const double min_x = start.min.x + std::min(0.0, displacement.x) - grow;
  const double max_x = start.max.x + std::max(0.0, displacement.x) + grow;
  const double min_y = start.min.y + std::min(0.0, displacement.y) - grow;
  const double max_y = start.max.y + std::max(0.0, displacement.y) + grow;
  return robot.min.x <= max_x && min_x <= robot.max.x && robot.min.y <= max_y && min_y <= robot.max.y;
}

// The earliest time in [start, end] at which the point moving linearly from `from` (at
// `start`) to `to` (at `end`) lies in `box` grown by `growth` per unit of time on every
// side. Per axis the point is inside while two linear inequalities c0 + c1 t <= 0 hold, so
// the times of contact are one interval, cut from [start, end] by each inequality in turn.
std::optional<double> earliest_inside_growing(geometry::Point from, geometry::Point to, double start, double end,
                                              const geometry::Box& box, double growth) {
  const double span = end - start;
  const geometry::Point velocity =
      span > 0 ? geometry::Point{(to.x - from.x) / span, (to.y - from.y) / span} : geometry::Point{0, 0};
  double earliest = start;
  double latest = end;
  const auto require = [&](double c0, double c1) {  // c0 + c1 t <= 0
    if (c1 > 0) {
      latest = std::min(latest, -c0 / c1);
    } else if (c1 < 0) {
      earliest = std::max(earliest, -c0 / c1);
    } else if (c0 > 0) {
      latest = -std::numeric_limits<double>::infinity();
    }
  };
  const auto axis = [&](double position, double speed, double low, double high) {
    const double at_zero = position - speed * start;  // the point's coordinate at time 0
    require(at_zero - high, speed - growth);
    require(low - at_zero, -speed - growth);
  };
  axis(from.x, velocity.x, box.min.x, box.max.x);
  axis(from.y, velocity.y, box.min.y, box.max.y);
  if (earliest > latest) return std::nullopt;
  return earliest;
}

// `earliest`, or an earlier time at which a piece of `robot` (its standstill after the last
// point included) meets what `meets(piece, start, end)` tests; pieces that start after a
// contact already found cannot come first.
template <typename Meets>
std::optional<double> earliest_along(const TimedPolyline& robot, std::optional<double> earliest, Meets meets) {
  for (std::size_t i = 0; i < robot.points.size(); ++i) {
    const bool last = i + 1 == robot.points.size();
    const double start = robot.times[i];
    const double end = last ? 1.0 : robot.times[i + 1];
    if (earliest && *earliest <= start) break;
    if (last && start >= 1) break;
    const geometry::Segment piece{robot.points[i], last ? robot.points[i] : robot.points[i + 1]};
    if (const auto time = meets(piece, start, end)) {
      if (!earliest || *time < *earliest) earliest = time;
      break;
    }
  }
  return earliest;
}

}  // namespace

std::optional<double> earliest_reachable_contact(const TimedPolyline& robot,
                                                 const std::vector<SensedObstacle>& obstacles, double unseen_speed,
                                                 double margin) {
  const geometry::Box reach = bounding_box(robot.points);
  std::optional<double> earliest;
  for (const SensedObstacle& obstacle : obstacles) {
    const double growth = obstacle.speed_per_tick.value_or(unseen_speed) + margin;
    if (!may_meet(reach, obstacle.box, {0, 0}, growth)) continue;
    earliest = earliest_along(robot, earliest, [&](const geometry::Segment& piece, double start, double end) {
      return earliest_inside_growing(piece.source, piece.target, start, end, obstacle.box, growth);
    });
  }
  return earliest;
}

std::optional<double> earliest_predicted_contact(const TimedPolyline& robot,
                                                 const std::vector<SensedObstacle>& obstacles, double horizon_ticks,
                                                 double margin) {
  const geometry::Box reach = bounding_box(robot.points);
  std::optional<double> earliest;
  for (const SensedObstacle& obstacle : obstacles) {
    const geometry::MovingBox motion{obstacle.box,
                                     {obstacle.per_tick.x * horizon_ticks, obstacle.per_tick.y * horizon_ticks}};
    if (!may_meet(reach, motion.start, motion.displacement, margin)) continue;
    earliest = earliest_along(robot, earliest,
                              [&](const geometry::Segment& piece, double start, double end) -> std::optional<double> {
                                const auto hit = geometry::swept_contact(piece, margin, motion, {start, end});
                                if (!hit) return std::nullopt;
                                return start + hit->parameter * (end - start);
                              });
  }
  return earliest;
}

}  // namespace replan::planners
