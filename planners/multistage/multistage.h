// The thesis's own planner, the simple multi-stage probabilistic algorithm (Barriga 2009,
// §3.2: Main, processMultiStage, arc, mut and postProcess, algorithms 3.3-3.7; partly
// published as Barriga, Araya-Lopez & Solar 2009):
//   1. the thesis's RRT-Connect variant (bidirectional_rrt.h), ignoring moving obstacles,
//      gives a path;
//   2. while the path is not collision free, the informed local search works on the
//      segment blocked closest to the robot: arc, then mut (local_search_operators.h);
//   3. postProcess (post_process.h) ends each call, dropping the waypoints it can.
// After `restart_seconds` of meeting the same obstacle first along the path (§4.2: one
// second), a new RRT-Connect path replaces it.
//
// Where the thesis leaves a choice open:
// - The robot moves while the path is repaired (the life-cycle figure 3.1 hands the path to
//   the robot after every round of local search and postProcess; §3.2 navigates "by
//   alternating" the two), but only along the path's collision-free beginning, up to the
//   first blocked segment: feasibility is the hard constraint (§1.1). Waiting for the whole
//   path instead tripled the mean time on map 2 (27 s against the thesis's 8). The robot
//   waits while RRT-Connect searches.
// - A restart is the first stage again: moving obstacles ignored, from the robot.
// - The restart clock runs while every call finds its path blocked first by the same
//   obstacle; it starts again when that obstacle changes, when the path is free, and at
//   each restart.
// - mut moves the first point of the blocked segment (b of b-c in figure 3.3);
//   when that point is the robot it moves the segment's other end, unless that is the goal.
// - postProcess ends every call, as in algorithm 3.4, except when the path is free, already
//   post-processed and nothing appeared or moved: then the call costs only the path's
//   validity check, one collision check per segment.
// - Within a call the segments before the blocked one stay free (arc and mut keep only free
//   segments), so the next collision is looked for from the blocked segment on: the same
//   answer as from the robot, for fewer checks.
#pragma once

#include <optional>
#include <vector>

#include "planners/core/bidirectional_rrt.h"
#include "planners/core/planner.h"
#include "planners/core/planner_description.h"

namespace replan::planners {

struct MultistageParameters {
  double vicinity = 40;
  double restart_seconds = 1;
};

class MultistagePlanner final : public Planner {
 public:
  MultistagePlanner(PlannerSetup setup, const MultistageParameters& parameters);

  void plan(const PlanningContext& context, const Budget& budget) override;
  // path() is the route's collision-free beginning: all of it once repaired.
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

 private:
  struct Collision {
    std::size_t segment;  // from route_[segment] to route_[segment + 1]
    geometry::ObstacleId obstacle;
  };
  struct Blockage {
    geometry::ObstacleId obstacle;
    double since;
  };

  // route_ again in full, from where the robot is now.
  void take_back_offered_part();
  void start_search(const PlanningContext& context);
  // The first stage; true once route_ holds its path.
  bool search_for_route(const PlanningContext& context, const Budget& budget);
  // The first blocked segment of route_ from `from` on, and what it meets first there.
  std::optional<Collision> first_collision(const geometry::CollisionChecker& known, std::size_t from) const;
  // Notes who blocks the path now; true when that has lasted restart_seconds.
  bool restart_is_due(const Collision& collision, double now);
  // The second stage, until route_ is free (nullopt) or the budget runs out.
  std::optional<Collision> repair(Collision collision, const geometry::CollisionChecker& known, const Budget& budget);

  PlannerSetup setup_;
  double vicinity_;
  double restart_seconds_;
  std::optional<BidirectionalRrt> search_;
  std::vector<geometry::Point> route_;  // the path worked on, robot first
  std::size_t offered_ = 0;             // route_'s first points, offered as path_: up to its first collision
  bool post_processed_ = false;
  std::optional<Blockage> blockage_;
};

PlannerDescription multistage_description();

}  // namespace replan::planners
