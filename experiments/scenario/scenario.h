// A scenario: everything a run needs besides the planner's name and the run index. Read
// from a TOML file by scenario_reader.h; every field's default is here, with its reason,
// and `replan show-defaults` prints them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <variant>

#include "geometry/nearest/nearest_neighbors.h"
#include "planners/core/budget.h"

namespace replan::experiments {

// The thesis's three settings (§4.1) and a plain static map for baselines.
enum class Environment {
  static_map,       // every obstacle known from the start, nothing moves
  dynamic,          // static obstacles known; moving obstacles always visible
  partially_known,  // the map's hidden obstacles appear when sensed
  unknown,          // every static obstacle of the map is hidden until sensed
};

// The machine a run plans on (experiments/scenario/conditions.h): today's, on which the
// budget never binds, or the thesis's, fitted to its tables, on which planning runs out of time.
enum class Conditions { today, thesis };

enum class ClockMode {
  work,        // deterministic: the per-tick budget counts collision checks and look-ups
  wall_clock,  // as in the thesis: the per-tick budget is real time; overruns stall the robot
};

// What touching an obstacle does to the robot. The thesis's S.R. ignores contacts (§4.3);
// the other two make a contact cost what it would cost a real robot.
enum class ContactRule {
  counted,  // only the contact counters move (the thesis)
  stop,     // the robot stands still for contact_stop_seconds while the world moves on
  fail,     // the run ends at the first contact, as a failure
};

struct MovingObstacles {
  int count = 0;  // the thesis's dynamic setting has 30
  // "The same size of the robot" (thesis §4.1.1): 10 x 10 squares.
  double half_size = 5;
  // Speeds are drawn uniformly in this range, as fractions of the robot's speed (§4.1.1).
  double min_speed_fraction = 0.10;
  double max_speed_fraction = 0.55;
  // Both fractions times this: the sensitivity sweep's one knob for obstacle speed, 1 keeping
  // the thesis's 10 % to 55 %.
  double speed_scale = 1.0;
  // Mean simulated seconds between random heading changes (exponentially distributed):
  // about a robot-width of travel at the slowest speed, so motion looks unpredictable.
  double mean_run_seconds = 1.0;
  // Where they start: the figure's positions (one `x y half_size` a line); obstacles beyond
  // the file's count start at random free positions. Relative to the scenario file.
  std::optional<std::filesystem::path> positions;
};

// A planner parameter as written in the file, kept with its line so that the planner
// catalogue, which knows the declared names and ranges, can report a bad one precisely.
struct ParameterSetting {
  std::variant<bool, std::int64_t, double, std::string> value;
  std::size_t line = 0;
};
using PlannerParameters = std::map<std::string, ParameterSetting>;

struct Scenario {
  std::string name;              // the file's stem unless given
  std::filesystem::path source;  // the scenario file, for messages
  std::filesystem::path map;     // relative to the scenario file
  Environment environment = Environment::static_map;
  std::optional<double> robot_half_size;  // overrides the map's

  // Map 1's shortest start-goal path is about 930 units (data/maps/README.md); at 150
  // units/s driving it takes 6.2 s, a little less than the thesis's best mean time there
  // (6.62 s, planning included), so the best planners can come close to the thesis.
  double robot_speed = 150;
  MovingObstacles moving;
  // Hidden obstacles are revealed when their rectangle comes within this distance of the
  // robot's centre: six robot widths, enough to replan before reaching them at top speed
  // (60 units is 0.4 s of driving) and short enough to force replans, as in the thesis.
  double sensor_range = 60;

  // 20 ticks a second: the robot moves 7.5 units a tick, under a robot width, so no thin
  // wall is skipped between two checks, and a moving obstacle at most 4.1 units.
  double tick_seconds = 0.05;
  ClockMode clock = ClockMode::work;
  // Work units per tick (one per collision check, one per look-up): about what a
  // thesis-era machine did in a 50 ms tick, and enough for the RRT-Connect variant to
  // connect map 1 in a few ticks.
  double work_per_tick = 2000;
  // What each counted thing weighs against work_per_tick: today one unit per check and per
  // look-up; under the thesis's conditions, microseconds of its machine per primitive.
  planners::WorkWeights work_weights;
  Conditions conditions = Conditions::today;
  double wall_seconds_per_tick = 0.05;  // real-time mode: the tick itself
  double cutoff_seconds = 300;          // the thesis's five minutes (§4.3)
  ContactRule contact = ContactRule::counted;
  double contact_stop_seconds = 1;  // ContactRule::stop: a shaken robot's pause

  int runs = 100;  // per planner, as in the thesis
  std::uint64_t seed = 1;
  geometry::NearestNeighborsKind nearest_neighbors = geometry::NearestNeighborsKind::logarithmic;

  // [planners.NAME] tables: parameter settings by planner name, checked by the catalogue.
  std::map<std::string, PlannerParameters> planner_parameters;
};

// The moving obstacles' slowest and fastest speeds, map units per second: the fractions,
// scaled, of the robot's speed.
inline double min_moving_speed(const Scenario& scenario) {
  return scenario.moving.min_speed_fraction * scenario.moving.speed_scale * scenario.robot_speed;
}
inline double max_moving_speed(const Scenario& scenario) {
  return scenario.moving.max_speed_fraction * scenario.moving.speed_scale * scenario.robot_speed;
}

std::string_view to_string(Environment environment);
std::string_view to_string(ClockMode mode);
std::string_view to_string(Conditions conditions);
std::string_view to_string(ContactRule rule);

}  // namespace replan::experiments
