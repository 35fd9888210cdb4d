// What a picture of one run shows, in map coordinates: the true map, what the robot
// sensed, where everything went, and what the planner had in mind at the end.
#pragma once

#include <string>
#include <vector>

#include "geometry/maps/map.h"

namespace replan::experiments {

struct RunPicture {
  std::string title;                   // e.g. "RRT-Connect on office-partial, run 3"
  const geometry::Map* map = nullptr;  // the true map: bounds, static and hidden obstacles
  // By obstacle id: a hidden obstacle the robot sensed. Ids beyond its size were not sensed.
  std::vector<bool> revealed;
  double robot_half_size = 0;
  geometry::Point start;
  geometry::Point goal;
  std::vector<geometry::Point> robot_path;  // the robot's centre at every tick, start first
  double moving_half_size = 0;
  std::vector<std::vector<geometry::Point>> moving_trails;  // per moving obstacle, its centre at every tick
  std::vector<geometry::Point> final_plan;                  // the planner's last path, robot first
  std::vector<geometry::Segment> tree_edges;                // the planner's tree(s), if any
  std::vector<geometry::Point> contacts;                    // where the robot touched an obstacle
};

}  // namespace replan::experiments
