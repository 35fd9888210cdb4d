// What a replay of one run needs, recorded tick by tick: the map, when each hidden
// obstacle was sensed, where the robot and every moving obstacle were, the path the planner
// meant the robot to follow, the C.C. and N.N. so far, every contact, and the planner's
// tree now and then. Written as compact JSON, which `replay_page.h` embeds in a page.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/sim/world.h"
#include "planners/core/planner.h"

namespace replan::experiments {

// The tree is the bulk of a replay (thousands of edges a tick for some planners), so it is
// recorded at ticks 0, N, 2N, ... and at the last tick only, and only when it differs from
// the snapshot before; the page shows the latest snapshot at or before the tick it draws.
// 10 ticks is half a second at the default tick.
inline constexpr std::uint64_t replay_tree_every_ticks = 10;

class RunReplay {
 public:
  // Once, before the first tick: the map and the moving obstacles' sizes.
  void start(const World& world, double tick_seconds, std::string title);
  // At the end of every tick, and at tick 0 before the first: the state the page draws.
  void record_tick(const World& world, const planners::Planner& planner, std::uint64_t lookups);
  // After the last tick: its tree, if record_tick did not take it.
  void finish(const World& world, const planners::Planner& planner);

  std::uint64_t ticks() const { return robot_.size(); }
  std::size_t contacts() const { return contacts_.size(); }
  void write_json(std::ostream& out) const;

 private:
  struct Contact {
    std::uint64_t tick;
    ContactEvent event;
  };
  struct TreeSnapshot {
    std::uint64_t tick;
    std::vector<geometry::Segment> edges;
  };
  void record_tree(const World& world, const planners::Planner& planner);

  std::string title_;
  geometry::Map map_;
  double tick_seconds_ = 0;
  double moving_half_size_ = 0;
  geometry::ObstacleId first_moving_id_ = 0;
  std::vector<std::int64_t> revealed_at_;             // by obstacle id: the tick it was sensed, -1 never
  std::vector<geometry::Point> robot_;                // by tick
  std::vector<std::vector<geometry::Point>> moving_;  // by tick, by moving obstacle
  std::vector<std::vector<geometry::Point>> plans_;   // by tick: the path, robot first
  std::vector<std::uint64_t> collision_checks_;       // by tick, so far
  std::vector<std::uint64_t> lookups_;                // by tick, so far
  std::vector<Contact> contacts_;
  std::vector<TreeSnapshot> trees_;
};

}  // namespace replan::experiments
