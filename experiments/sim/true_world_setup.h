// The true world of one run as the scenario and the run index fix it, before any planner
// acts: the map with every obstacle, the moving obstacles' starts, and the random stream
// that then drives their motion. The simulation and the re-check of an executed trace
// (execution_check.h) both build it here, so they see the same world.
#pragma once

#include <vector>

#include "experiments/scenario/scenario.h"
#include "experiments/sim/square.h"
#include "geometry/base/random.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map.h"

namespace replan::experiments {

// The scenario's map, every static obstacle hidden in the unknown environment. Throws
// ScenarioError when it names no map, gives no start or goal, or the start collides.
// A copy of the shared map while a SharedWorldFiles holds it.
geometry::Map load_true_map(const Scenario& scenario);

// A checker of squares of `half_size` among `map`'s obstacles, as make_collision_checker
// builds it. While a SharedWorldFiles holds a map equal to `map` and built this checker of
// it, a copy of that one.
geometry::CollisionChecker load_collision_checker(const geometry::Map& map, double half_size,
                                                  geometry::HiddenObstacles hidden);

// While it lives, load_true_map, load_collision_checker and moving_starts copy these
// scenarios' maps, their obstacle indices and the moving obstacles' positions from this
// process's memory instead of reading the files and building the indices again: a parent
// that forks its runs does it once and its children share it (copy-on-write). A file that
// cannot be read is left out, so its runs meet the error themselves. One at a time.
class SharedWorldFiles {
 public:
  explicit SharedWorldFiles(const std::vector<const Scenario*>& scenarios);
  ~SharedWorldFiles();
  SharedWorldFiles(const SharedWorldFiles&) = delete;
  SharedWorldFiles& operator=(const SharedWorldFiles&) = delete;
};

// The stream of run `run` that places and then moves the moving obstacles.
Random world_random(const Scenario& scenario, int run);

// The moving obstacles' initial squares, drawn from `random` (which moves on).
std::vector<Square> moving_starts(const Scenario& scenario, const geometry::Map& map, Random& random);

}  // namespace replan::experiments
