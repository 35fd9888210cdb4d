#include "planners/safety/velocity_obstacle_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <tuple>

#include "planners/core/parameter_table.h"
#include "planners/safety/predicted_contact.h"

namespace replan::planners {
namespace {

const ParameterTable<VelocityObstacleParameters>& velocity_obstacle_table() {
  using Table = ParameterTable<VelocityObstacleParameters>;
  static const Table table({
      Table::integer(
          "vo_horizon_ticks", 1, 200, [](auto& p) -> auto& { return p.horizon_ticks; },
          "ticks over which the obstacles are predicted at constant velocity; 10 (0.5 s at the thesis's "
          "50 ms tick), half the obstacles' mean straight run: with the coming tick judged by what the "
          "obstacles may reach, over 100 runs each of dynamic maps 1 and 2 and of 50 obstacles, 20 took "
          "2-4 % longer to the goal with no fewer contacts, and 6, 8, 12 or 15 were no better"),
      Table::integer(
          "vo_headings", 0, 64, [](auto& p) -> auto& { return p.headings; },
          "straight steps off the path, in as many headings evenly around the circle starting along the "
          "path (0: only speeds along the path); 16 leaves no gap wider than 22.5 degrees"),
      Table::integer(
          "vo_speeds", 1, 10, [](auto& p) -> auto& { return p.speeds; },
          "speeds per heading and along the path, 1/n to n/n of the robot's speed (waiting is always a "
          "candidate); 3 lets the robot slow for a crossing obstacle without many candidates"),
      Table::number(
          "vo_margin", 0, 20, [](auto& p) -> auto& { return p.margin; },
          "distance by which each predicted obstacle is grown on every side, and by which what it may "
          "reach grows in a tick beyond its speed, covering rounding and a course slightly off the "
          "prediction; 0.5, an eighth of the 4.1 an obstacle at 55 % of the robot's speed travels in a "
          "tick: over the runs above 1 took up to 3 % longer to the goal with no fewer contacts"),
      Table::number(
          "vo_unseen_speed", 0, 10, [](auto& p) -> auto& { return p.unseen_speed; },
          "how fast, as a fraction of the robot's speed, an obstacle not yet seen moving may come in the "
          "coming tick (one seen moving keeps its sensed speed): the environment's top obstacle speed, "
          "known beforehand as the robot's own is; 0.55, the thesis's (section 4.1.1)"),
  });
  return table;
}

geometry::Point towards(geometry::Point from, geometry::Point to, double fraction) {
  return {from.x + fraction * (to.x - from.x), from.y + fraction * (to.y - from.y)};
}

// The robot driving `route` at `per_tick` for the horizon of `ticks`; it stops at the end.
TimedPolyline along(const std::vector<geometry::Point>& route, double per_tick, double ticks) {
  TimedPolyline motion{{route.front()}, {0}};
  const double total = per_tick * ticks;
  double travelled = 0;
  for (std::size_t i = 0; i + 1 < route.size() && total > 0; ++i) {
    const double leg = distance(route[i], route[i + 1]);
    if (travelled + leg >= total) {
      motion.points.push_back(towards(route[i], route[i + 1], leg > 0 ? (total - travelled) / leg : 1));
      motion.times.push_back(1);
      return motion;
    }
    travelled += leg;
    motion.points.push_back(route[i + 1]);
    motion.times.push_back(std::min(1.0, travelled / total));
  }
  return motion;
}

// The point `distance` along `route` (its end when shorter).
geometry::Point point_along(const std::vector<geometry::Point>& route, double distance) {
  return along(route, distance, 1).points.back();
}

}  // namespace

VelocityObstaclePlanner::VelocityObstaclePlanner(std::unique_ptr<Planner> wrapped,
                                                 const VelocityObstacleParameters& parameters)
    : wrapped_(std::move(wrapped)), parameters_(parameters) {}

void VelocityObstaclePlanner::plan(const PlanningContext& context, const Budget& budget) {
  robot_ = context.robot;
  known_ = &context.known;
  estimate_.observe(context.known.moving_obstacles(), context.now);
  if (way_back_.size() > 2 &&
      context.known.is_free(geometry::Segment{robot_, way_back_.back()}, geometry::ObstacleScope::static_only)) {
    way_back_ = Path({robot_, way_back_.back()});
  }
  if (way_back_.empty()) {
    wrapped_->plan(context, budget);
  } else {
    const PlanningContext at_anchor{way_back_.back(), context.goal, context.known, context.changes, context.now};
    wrapped_->plan(at_anchor, budget);
  }
  restarts_ = wrapped_->restarts();
  publish_path();
}

std::vector<geometry::Point> VelocityObstaclePlanner::route() const {
  std::vector<geometry::Point> points =
      way_back_.empty() ? std::vector<geometry::Point>{robot_} : way_back_.waypoints();
  const Path& path = wrapped_->path();
  if (wrapped_->may_advance() && path.size() > 1)
    points.insert(points.end(), path.waypoints().begin() + 1, path.waypoints().end());
  return points;
}

void VelocityObstaclePlanner::publish_path() {
  if (way_back_.empty()) {
    path_ = wrapped_->path();
    return;
  }
  std::vector<geometry::Point> points = way_back_.waypoints();
  const Path& path = wrapped_->path();
  if (path.size() > 1) points.insert(points.end(), path.waypoints().begin() + 1, path.waypoints().end());
  path_ = Path(std::move(points));
}

std::vector<geometry::Point> VelocityObstaclePlanner::advance_robot(double distance) {
  const std::vector<geometry::Point> followed = route();
  const double ticks = parameters_.horizon_ticks;
  const std::vector<SensedObstacle>& obstacles = estimate_.obstacles();
  const double unseen_speed = parameters_.unseen_speed * distance;
  // A candidate's contacts: over the coming tick with what the obstacles may reach (`tick`,
  // the robot driving its step at full speed and then standing, as it will), and over the
  // horizon with their constant-velocity prediction (the candidate kept up at its speed).
  struct Contacts {
    std::optional<double> tick;
    std::optional<double> horizon;
    bool any() const { return tick || horizon; }
  };
  const auto assess = [&](const TimedPolyline& this_tick, const TimedPolyline& over_horizon) {
    return Contacts{earliest_reachable_contact(this_tick, obstacles, unseen_speed, parameters_.margin),
                    earliest_predicted_contact(over_horizon, obstacles, ticks, parameters_.margin)};
  };
  const auto along_route = [&](double per_tick) {
    TimedPolyline this_tick = along(followed, per_tick, 1);
    if (per_tick > 0) {
      for (double& time : this_tick.times) time *= per_tick / distance;
    }
    return assess(this_tick, along(followed, per_tick, ticks));
  };
  // The wrapped planner's own step, when admissible, is the one it would take bare.
  if (!along_route(distance).any()) return drive_route(distance);

  const geometry::Point preferred = point_along(followed, distance);
  const geometry::Point ahead = preferred != robot_ ? preferred : followed.size() > 1 ? followed[1] : robot_;
  const double base = ahead != robot_ ? std::atan2(ahead.y - robot_.y, ahead.x - robot_.x) : 0;
  struct Scored {
    Candidate candidate;
    Contacts contacts;
    double cost;
  };
  std::vector<Scored> scored;
  const auto end_of_step = [&](const Candidate& c) {
    return geometry::Point{robot_.x + c.distance * c.heading.x, robot_.y + c.distance * c.heading.y};
  };
  for (int k = parameters_.speeds; k >= 0; --k) {  // along the route, slower, then waiting
    const double per_tick = distance * k / parameters_.speeds;
    scored.push_back(
        {{true, {}, per_tick}, along_route(per_tick), geometry::distance(point_along(followed, per_tick), preferred)});
  }
  for (int j = 0; j < parameters_.headings; ++j) {
    const double angle = base + 2 * std::numbers::pi * j / parameters_.headings;
    const geometry::Point heading{std::cos(angle), std::sin(angle)};
    // Kept up over the horizon, a heading ends at the first known static obstacle on it,
    // where the robot would stand: a step into a dead end is judged by what comes there.
    const double longest = distance * ticks;
    const geometry::Point farthest{robot_.x + longest * heading.x, robot_.y + longest * heading.y};
    const auto wall = known_->first_contact(geometry::Segment{robot_, farthest}, geometry::ObstacleScope::static_only);
    const double open = wall ? wall->parameter * longest : longest;
    for (int k = parameters_.speeds; k >= 1; --k) {
      const double per_tick = distance * k / parameters_.speeds;
      if (per_tick >= open) continue;
      const Candidate step{false, heading, per_tick};
      const geometry::Point stop = end_of_step(step);
      const double driven = std::min(open, per_tick * ticks);
      const geometry::Point at_horizon{robot_.x + driven * heading.x, robot_.y + driven * heading.y};
      scored.push_back(
          {step,
           assess({{robot_, stop}, {0, per_tick / distance}}, {{robot_, at_horizon}, {0, driven / (per_tick * ticks)}}),
           geometry::distance(stop, preferred)});
    }
  }
  // Clear of what the obstacles may reach in the tick first, then admissible over the
  // horizon, nearest the path's step; failing either, the latest first contact.
  const auto rank = [](const Scored& s) {
    const Contacts& c = s.contacts;
    return std::tuple(c.tick.has_value(), c.tick ? -*c.tick : 0, c.horizon.has_value(), c.horizon ? -*c.horizon : 0,
                      s.cost);
  };
  std::stable_sort(scored.begin(), scored.end(), [&](const Scored& a, const Scored& b) { return rank(a) < rank(b); });
  // Waiting follows the route, so some candidate is always taken.
  const Candidate chosen = std::find_if(scored.begin(), scored.end(), [&](const Scored& option) {
                             return option.candidate.follows_route ||
                                    known_->is_free(geometry::Segment{robot_, end_of_step(option.candidate)},
                                                    geometry::ObstacleScope::static_only);
                           })->candidate;
  if (chosen.follows_route) return drive_route(chosen.distance);
  const geometry::Point stop = end_of_step(chosen);
  step_off_path(stop);
  publish_path();
  return {robot_, stop};
}

void VelocityObstaclePlanner::step_off_path(geometry::Point stop) {
  const geometry::Point anchor = way_back_.empty() ? robot_ : way_back_.back();
  const Path& path = wrapped_->path();
  if (wrapped_->may_advance() && path.size() > 1 && path.waypoints()[1] != anchor) {
    // Rejoin ahead, at 45 degrees to the path's first leg, so that the progress the step
    // made along the path is kept: the wrapped planner drives its path there.
    const geometry::Point next = path.waypoints()[1];
    const double leg = geometry::distance(anchor, next);
    const geometry::Point along_leg{(next.x - anchor.x) / leg, (next.y - anchor.y) / leg};
    const geometry::Point offset{stop.x - anchor.x, stop.y - anchor.y};
    const double ahead = offset.x * along_leg.x + offset.y * along_leg.y;
    const double aside = std::abs(offset.x * along_leg.y - offset.y * along_leg.x);
    const double rejoin = std::clamp(ahead + aside, 0.0, leg);
    const geometry::Point at = rejoin == leg ? next : towards(anchor, next, rejoin / leg);
    if (rejoin > 0 && known_->is_free(geometry::Segment{stop, at}, geometry::ObstacleScope::static_only)) {
      wrapped_->advance_robot(rejoin);
      way_back_ = Path({stop, wrapped_->path().front()});
      return;
    }
  }
  std::vector<geometry::Point> back{stop};
  const std::vector<geometry::Point> before =
      way_back_.empty() ? std::vector<geometry::Point>{robot_} : way_back_.waypoints();
  back.insert(back.end(), before.begin(), before.end());
  way_back_ = Path(std::move(back));
}

std::vector<geometry::Point> VelocityObstaclePlanner::drive_route(double distance) {
  if (way_back_.empty()) {
    std::vector<geometry::Point> driven =
        wrapped_->may_advance() ? wrapped_->advance_robot(distance) : std::vector<geometry::Point>{robot_};
    publish_path();
    return driven.empty() ? std::vector<geometry::Point>{robot_} : driven;
  }
  // Back along the way back, landing exactly on its points, then on along the path.
  std::vector<geometry::Point> points = way_back_.waypoints();
  std::vector<geometry::Point> driven{robot_};
  double remaining = distance;
  std::size_t at = 0;
  while (at + 1 < points.size()) {
    const double leg = geometry::distance(points[at], points[at + 1]);
    if (leg > remaining) {
      const geometry::Point stop = towards(points[at], points[at + 1], remaining / leg);
      driven.push_back(stop);
      points.erase(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(at));
      points.front() = stop;
      way_back_ = Path(std::move(points));
      publish_path();
      return driven;
    }
    remaining -= leg;
    ++at;
    driven.push_back(points[at]);
  }
  way_back_.clear();
  if (remaining > 0 && wrapped_->may_advance()) {
    const std::vector<geometry::Point> rest = wrapped_->advance_robot(remaining);
    if (rest.size() > 1) driven.insert(driven.end(), rest.begin() + 1, rest.end());
  }
  publish_path();
  return driven;
}

PlannerDescription with_velocity_obstacles(const PlannerDescription& wrapped) {
  const auto& table = velocity_obstacle_table();
  PlannerDescription description{
      wrapped.name + std::string(velocity_obstacle_suffix),
      wrapped.name +
          " behind a velocity-obstacle safety layer: the sensed moving obstacles predicted at constant "
          "velocity, the robot's step (speed and heading, waiting and backing off included) chosen clear "
          "of them while following " +
          wrapped.name + "'s path",
      wrapped.parameters,
      {},
      "Fiorini & Shiller 1998, Motion planning in dynamic environments using velocity obstacles, IJRR 17(7)" +
          (wrapped.citation.empty() ? std::string() : "; wrapping " + wrapped.citation)};
  for (ParameterDeclaration& declaration : table.declarations())
    description.parameters.push_back(std::move(declaration));
  description.make = [make_wrapped = wrapped.make, &table](PlannerSetup setup) -> std::unique_ptr<Planner> {
    const VelocityObstacleParameters parameters = table.bind(setup.parameters);
    ParameterValues own = std::move(setup.parameters);
    for (const ParameterDeclaration& declaration : table.declarations()) own.erase(declaration.name);
    std::unique_ptr<Planner> inner =
        make_wrapped(PlannerSetup{setup.nearest_neighbors, setup.lookups, std::move(setup.random), std::move(own)});
    return std::make_unique<VelocityObstaclePlanner>(std::move(inner), parameters);
  };
  return description;
}

}  // namespace replan::planners
