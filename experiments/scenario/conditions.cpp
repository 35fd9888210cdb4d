#include "experiments/scenario/conditions.h"

namespace replan::experiments {
namespace {

// Fitted by thesis-cost-fit.md on today's quick reproduction (`replan reproduce --quick`:
// 10 runs of each planner in each of the five settings), in microseconds of the thesis's
// machine. The fit leaves cells at 0: rectangles tested explain the time better, and
// they are what makes map 2's checks dearer (about 20 a check there, 3 on map 1).
constexpr double thesis_microseconds_per_cell = 0;
constexpr double thesis_microseconds_per_rectangle = 20.07;
constexpr double thesis_microseconds_per_point = 33.61;
// The whole 50 ms tick, in those microseconds: the thesis planned in the tick's time.
constexpr double thesis_work_per_tick = 50'000;
constexpr double thesis_robot_speed = 165;

}  // namespace

void apply_conditions(Scenario& scenario, Conditions conditions) {
  const Scenario today;
  scenario.conditions = conditions;
  if (conditions == Conditions::today) {
    scenario.robot_speed = today.robot_speed;
    scenario.work_per_tick = today.work_per_tick;
    scenario.work_weights = today.work_weights;
    return;
  }
  scenario.robot_speed = thesis_robot_speed;
  scenario.work_per_tick = thesis_work_per_tick;
  scenario.work_weights = {.collision_check = 0,
                           .lookup = 0,
                           .cell_walked = thesis_microseconds_per_cell,
                           .rectangle_tested = thesis_microseconds_per_rectangle,
                           .point_visited = thesis_microseconds_per_point};
}

}  // namespace replan::experiments
