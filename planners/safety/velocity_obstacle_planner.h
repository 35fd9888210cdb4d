// `NAME+vo`: any planner, built-in or plugin, behind a velocity-obstacle safety layer
// (Fiorini, P. & Shiller, Z. 1998, "Motion planning in dynamic environments using velocity
// obstacles", International Journal of Robotics Research 17(7): 760-772). The wrapped
// planner plans as it always does; each tick the layer estimates the moving obstacles'
// velocities from what the robot senses (obstacle_motion_estimate.h), predicts them at
// constant velocity over a horizon, and chooses the robot's step among candidates: along
// the wrapped planner's path at a few speeds, waiting, or a straight step in one of a few
// headings (backing off included). A candidate is admissible when, over the coming tick,
// it keeps clear of everything each obstacle may reach whichever way it turns (its sensed
// speed, or the environment's top speed before it is seen moving), and touches no
// obstacle predicted at constant velocity within the horizon (predicted_contact.h); of
// those the layer takes the one ending nearest where the full step along the path would,
// and when none is admissible the one whose first contact comes latest, clear in the
// coming tick first.
//
// Departures from Fiorini & Shiller:
// - No velocity-space cone: the robot and obstacles are squares and a path-following
//   candidate turns at waypoints, so each candidate is tested directly by the exact swept
//   test against the predicted motion, with a margin for a change of course.
// - The obstacles do not cooperate, so there is no reciprocal form (no RVO/ORCA); velocities
//   are estimated by finite differences of sightings, never read from the true motion.
// - Fiorini & Shiller trust the obstacles' velocities; ours turn at random (one tick's
//   prediction is wrong after a turn) and are first sensed with no velocity at all, so the
//   coming tick is judged by the obstacles' reachable regions instead (clear for the tick
//   whichever way an obstacle turns, if it keeps the speed sensed and the wrapped planner
//   drives its path), and the horizon by the prediction.
// - A straight candidate is kept up over the horizon only as far as the first known static
//   obstacle on its heading, where the robot would stand: a step into a dead end is judged
//   by what comes there.
// - The choice among admissible candidates is the one ending nearest the path's step
//   (their "avoidance maneuver" towards the goal velocity), over a finite set of speeds and
//   headings rather than the reachable-velocity polygon.
// - After a step off the path the robot keeps a way back to a point of the path (the
//   anchor): ahead on the path's first leg, at 45 degrees, when that line is free of
//   static obstacles (the wrapped planner drives its path to it), else the steps it took,
//   retraced, shortened to a line when that is free. The wrapped planner is told the robot
//   stands at the anchor, so its path stays its own, and the robot drives the way back
//   before the path again.
// - Static obstacles: each heading is looked along for its first known static obstacle
//   over the horizon (one counted check a heading, on the ticks the layer steps in) and
//   the chosen step is checked against the known static world (one more); the way back
//   retraces checked steps, and the path itself is the wrapped planner's own.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "planners/core/planner.h"
#include "planners/core/planner_description.h"
#include "planners/safety/obstacle_motion_estimate.h"

namespace replan::planners {

inline constexpr std::string_view velocity_obstacle_suffix = "+vo";

struct VelocityObstacleParameters {
  int horizon_ticks = 10;
  int headings = 16;
  int speeds = 3;
  double margin = 0.5;
  double unseen_speed = 0.55;
};

class VelocityObstaclePlanner final : public Planner {
 public:
  VelocityObstaclePlanner(std::unique_ptr<Planner> wrapped, const VelocityObstacleParameters& parameters);

  void plan(const PlanningContext& context, const Budget& budget) override;
  // The layer decides every tick, waiting included.
  bool may_advance() const override { return true; }
  void append_tree_edges(std::vector<geometry::Segment>& out) const override { wrapped_->append_tree_edges(out); }
  // Chooses the step against the obstacles sensed by the plan() of the same tick.
  std::vector<geometry::Point> advance_robot(double distance) override;

 private:
  struct Candidate {
    bool follows_route = true;  // else a straight step along `heading`
    geometry::Point heading{};
    double distance = 0;  // per tick
  };
  // Where the robot may follow: the way back, then the wrapped planner's path when it may.
  std::vector<geometry::Point> route() const;
  std::vector<geometry::Point> drive_route(double distance);
  // The way back after a straight step to `stop`.
  void step_off_path(geometry::Point stop);
  void publish_path();

  std::unique_ptr<Planner> wrapped_;
  VelocityObstacleParameters parameters_;
  ObstacleMotionEstimate estimate_;
  const geometry::CollisionChecker* known_ = nullptr;  // the last plan()'s
  geometry::Point robot_{};
  Path way_back_;  // the robot first, the anchor last; empty while on the wrapped path
};

// NAME+vo from NAME's description: NAME's parameters and the layer's (named vo_*).
PlannerDescription with_velocity_obstacles(const PlannerDescription& wrapped);

}  // namespace replan::planners
