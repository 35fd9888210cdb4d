#include "experiments/sim/execution_check.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "experiments/sim/moving_obstacle_motion.h"
#include "experiments/sim/true_world_setup.h"
#include "geometry/base/number_text.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/collision/penetration.h"
#include "geometry/exact/contact.h"
#include "geometry/exact/swept_contact.h"

namespace replan::experiments {
namespace {

std::string point_text(geometry::Point p) { return "(" + number_text(p.x) + ", " + number_text(p.y) + ")"; }

}  // namespace

std::vector<ExecutionContact> check_execution(const Scenario& scenario, int run, const std::vector<TracedTick>& trace) {
  const geometry::Map map = load_true_map(scenario);
  Random random = world_random(scenario, run);
  std::vector<Square> starts = moving_starts(scenario, map, random);
  MovingObstacleMotion motion(map, std::move(starts), min_moving_speed(scenario), max_moving_speed(scenario),
                              scenario.moving.mean_run_seconds, std::move(random));
  const geometry::CollisionChecker boundary_checker =
      geometry::make_collision_checker(map, geometry::HiddenObstacles::included);
  const geometry::PenetrationChecker depths(map);
  const double half_size = map.robot_half_size;
  const auto moving_id = [&](std::size_t i) { return static_cast<geometry::ObstacleId>(map.obstacles.size() + i); };

  const auto check_moving_at = [&](const TracedTick& tick) {
    if (tick.moving_centres.size() != motion.size()) {
      throw std::runtime_error("the trace has " + std::to_string(tick.moving_centres.size()) +
                               " moving obstacles, run " + std::to_string(run) + " of " + scenario.name + " has " +
                               std::to_string(motion.size()));
    }
    for (std::size_t i = 0; i < motion.size(); ++i) {
      if (tick.moving_centres[i] != motion.centre(i)) {
        throw std::runtime_error("at tick " + std::to_string(tick.tick) + " the trace puts moving obstacle " +
                                 std::to_string(moving_id(i)) + " at " + point_text(tick.moving_centres[i]) + ", run " +
                                 std::to_string(run) + " of " + scenario.name + " at " + point_text(motion.centre(i)) +
                                 ": not a trace of this run");
      }
    }
  };
  if (trace.front().robot.end() != *map.start) {
    throw std::runtime_error("the trace starts at " + point_text(trace.front().robot.end()) + ", " + scenario.name +
                             " at " + point_text(*map.start));
  }
  check_moving_at(trace.front());

  std::vector<ExecutionContact> contacts;
  std::set<geometry::ObstacleId> touched_before;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    const double tick_start = static_cast<double>(k - 1) * scenario.tick_seconds;
    std::vector<geometry::MovingBox> moving(motion.size());
    for (std::size_t i = 0; i < motion.size(); ++i) moving[i].start = motion.footprint(i);
    motion.advance(scenario.tick_seconds);
    for (std::size_t i = 0; i < motion.size(); ++i) moving[i].displacement = motion.displacement_last_tick(i);
    check_moving_at(trace[k]);

    std::map<geometry::ObstacleId, ExecutionContact> earliest;
    const auto touch = [&](const ExecutionContact& contact) {
      const auto found = earliest.find(contact.obstacle);
      if (found == earliest.end() || contact.time < found->second.time) earliest[contact.obstacle] = contact;
    };
    for (const RobotMotion::Piece& piece : trace[k].robot.pieces()) {
      const auto time_at = [&](double parameter) {
        return tick_start +
               (piece.start_time + parameter * (piece.end_time - piece.start_time)) * scenario.tick_seconds;
      };
      for (const geometry::Penetration& met : depths.penetrations(piece.motion)) {
        if (met.obstacle == geometry::map_boundary_id) {
          const auto first = boundary_checker.first_contact(piece.motion, geometry::ObstacleScope::static_only);
          const double parameter = first && first->obstacle == met.obstacle ? first->parameter : 0;
          touch({time_at(parameter), met.obstacle, false, met.depth});
        } else if (const auto hit = geometry::swept_contact(piece.motion, half_size, map.obstacles[met.obstacle].box)) {
          touch({time_at(hit->parameter), met.obstacle, false, met.depth});
        }
      }
      for (std::size_t i = 0; i < motion.size(); ++i) {
        if (const auto hit =
                geometry::swept_contact(piece.motion, half_size, moving[i], {piece.start_time, piece.end_time})) {
          touch({time_at(hit->parameter), moving_id(i), true, std::nullopt});
        }
      }
    }
    std::set<geometry::ObstacleId> touched;
    for (const auto& [id, contact] : earliest) {
      touched.insert(id);
      if (!touched_before.count(id)) contacts.push_back(contact);
    }
    touched_before = std::move(touched);
  }
  std::stable_sort(contacts.begin(), contacts.end(), [](const ExecutionContact& a, const ExecutionContact& b) {
    return a.time < b.time || (a.time == b.time && a.obstacle < b.obstacle);
  });
  return contacts;
}

}  // namespace replan::experiments
