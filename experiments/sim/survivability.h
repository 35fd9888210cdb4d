// How hard a dynamic scenario is, apart from any planner: how long a robot standing still
// at a random free place survives before a moving obstacle touches it ("survivability",
// Shi et al., 2024). Each run index gives the obstacle motion of that run of every planner
// (the robot stays at its start, so the obstacles move as in a run whose robot never
// leaves it); the places are drawn from a stream of their own.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "experiments/scenario/scenario.h"
#include "geometry/exact/primitives.h"

namespace replan::experiments {

struct SurvivalOptions {
  int runs = 20;            // run indices 0 .. runs-1
  std::size_t places = 20;  // per run
  double horizon_seconds = 60;
};

struct Survival {
  int run = 0;
  geometry::Point place;  // the robot's centre, free of every static obstacle
  // The first time a moving obstacle touches the robot standing there (exact swept test,
  // touching counts); nullopt if none does within the horizon.
  std::optional<double> touched_seconds;
};

// Throws ScenarioError for a scenario that cannot be run, or whose map leaves no free place
// (after 1000 draws per place).
std::vector<Survival> survival_of(const Scenario& scenario, const SurvivalOptions& options);

}  // namespace replan::experiments
