#include "experiments/sim/simulation.h"

#include <chrono>
#include <cmath>
#include <ctime>

#include "experiments/scenario/planner_parameters.h"
#include "experiments/sim/tick_trace.h"
#include "experiments/sim/true_world_setup.h"
#include "experiments/sim/wall_clock_overrun.h"
#include "experiments/sim/world.h"
#include "geometry/base/fnv1a.h"
#include "planners/catalogue/make_planner.h"

namespace replan::experiments {
namespace {

// Keeps the planner's stream apart from the world's (true_world_setup.cpp).
constexpr std::uint64_t planner_stream = 2;

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace

RunRecord simulate_run(const Scenario& scenario, const planners::PlannerDescription& planner, int run,
                       const RunOutputs& outputs) {
  const planners::ParameterValues parameters = resolve_planner_parameters(scenario, planner);
  geometry::Map map = load_true_map(scenario);
  const auto run_key = static_cast<std::uint64_t>(run);
  Random world_stream = world_random(scenario, run);
  std::vector<Square> starts = moving_starts(scenario, map, world_stream);
  World world(scenario, map, std::move(starts), world_stream);

  geometry::LookupCounter lookups;
  const std::unique_ptr<planners::Planner> planning =
      planners::make_planner(planner, Random::stream({scenario.seed, run_key, planner_stream, fnv1a(planner.name)}),
                             lookups, parameters, scenario.nearest_neighbors);

  RunRecord record;
  record.scenario = scenario.name;
  record.planner = planner.name;
  record.run = run;
  record.seed = scenario.seed;

  const geometry::Point goal = *map.goal;
  const double step = scenario.robot_speed * scenario.tick_seconds;
  const auto wall_budget = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(scenario.wall_seconds_per_tick));
  std::uint64_t ticks_stalled_by_overrun = 0;
  // ContactRule::stop: ticks the robot still stands after its last new contact.
  const auto ticks_per_contact_stop =
      static_cast<std::uint64_t>(std::ceil(scenario.contact_stop_seconds / scenario.tick_seconds));
  std::uint64_t ticks_stopped_by_contact = 0;
  bool ended_by_contact = false;
  std::vector<geometry::Point> robot_path{world.robot()};
  std::vector<std::vector<geometry::Point>> trails(world.moving_count());
  const auto record_trails = [&] {
    if (!outputs.picture) return;
    for (std::size_t i = 0; i < world.moving_count(); ++i) trails[i].push_back(world.moving_centre(i));
  };
  record_trails();
  if (outputs.trace) {
    write_trace_header(world, *outputs.trace);
    write_trace_row(world, 0, false, *outputs.trace);
  }
  const std::string title = planner.name + " on " + scenario.name + ", run " + std::to_string(run);
  if (outputs.replay) {
    outputs.replay->start(world, scenario.tick_seconds, title);
    outputs.replay->record_tick(world, *planning, lookups.lookups);
  }

  while (world.robot() != goal && world.now() < scenario.cutoff_seconds) {
    bool moved = false;
    std::vector<geometry::Point> driven{world.robot()};
    if (ticks_stalled_by_overrun > 0) {
      // Real-time mode: the robot waits for the plan that overran while the
      // world moves on.
      --ticks_stalled_by_overrun;
    } else {
      const planners::PlanningContext context{world.robot(), goal, world.known(), world.changes(), world.now()};
      const double cpu_before = thread_cpu_seconds();
      const auto wall_before = std::chrono::steady_clock::now();
      const planners::Budget budget =
          scenario.clock == ClockMode::work
              ? planners::Budget::of_work(scenario.work_per_tick, world.known(), lookups, scenario.work_weights)
              : planners::Budget::of_wall_clock(wall_budget);
      planning->plan(context, budget);
      record.planning_cpu_seconds += thread_cpu_seconds() - cpu_before;
      if (outputs.tick_work && scenario.clock == ClockMode::work) outputs.tick_work->push_back(budget.spent());
      world.forget_changes();
      bool plan_in_time = true;
      if (scenario.clock == ClockMode::wall_clock) {
        const OverrunStall stall =
            stall_after_planning(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_before).count(),
                                 scenario.tick_seconds);
        plan_in_time = stall.moves_this_tick;
        ticks_stalled_by_overrun = stall.further_ticks;
      }
      if (plan_in_time && planning->may_advance() && ticks_stopped_by_contact == 0) {
        driven = planning->advance_robot(step);
        moved = driven.back() != world.robot();
      }
    }
    if (ticks_stopped_by_contact > 0) --ticks_stopped_by_contact;
    const RobotMotion motion = drive(driven, step);
    if (outputs.trace) write_trace_pieces(motion, record.ticks + 1, world.now(), scenario.tick_seconds, *outputs.trace);
    for (const RobotMotion::Piece& piece : motion.pieces()) {
      record.path_length += geometry::distance(piece.motion.source, piece.motion.target);
    }
    const std::size_t contacts_before = world.contacts().size();
    world.advance(motion);
    ++record.ticks;
    if (world.contacts().size() > contacts_before) {
      ended_by_contact = scenario.contact == ContactRule::fail;
      if (scenario.contact == ContactRule::stop) ticks_stopped_by_contact = ticks_per_contact_stop;
    }
    if (!moved && world.robot() != goal) record.stalled_seconds += scenario.tick_seconds;
    robot_path.push_back(world.robot());
    record_trails();
    if (outputs.trace) write_trace_row(world, record.ticks, moved, *outputs.trace);
    if (outputs.replay) outputs.replay->record_tick(world, *planning, lookups.lookups);
    if (ended_by_contact) break;
  }
  if (outputs.replay) outputs.replay->finish(world, *planning);

  record.success = world.robot() == goal && !ended_by_contact;
  if (record.success) record.time_to_goal = world.now();
  record.contacts = world.contacts().size();
  if (!world.contacts().empty()) record.first_contact_time = world.contacts().front().time;
  record.success_without_contact = record.success && world.contacts().empty();
  record.collision_checks = world.known().collision_checks();
  record.lookups = lookups.lookups;
  const geometry::CollisionWork& work = world.known().collision_work();
  record.cells_walked = work.cells_walked;
  record.static_rectangles_tested = work.static_rectangles_tested;
  record.moving_rectangles_tested = work.moving_rectangles_tested;
  record.points_visited = lookups.points_visited;
  record.restarts = planning->restarts();
  if (std::isfinite(world.min_clearance())) record.min_clearance = world.min_clearance();

  if (outputs.picture && outputs.map) {
    *outputs.map = world.map();
    RunPicture& picture = *outputs.picture;
    picture.title = title;
    picture.map = outputs.map;
    picture.revealed = world.revealed();
    picture.robot_half_size = world.map().robot_half_size;
    picture.start = *world.map().start;
    picture.goal = goal;
    picture.robot_path = std::move(robot_path);
    picture.moving_half_size = world.moving_half_size();
    picture.moving_trails = std::move(trails);
    picture.final_plan = planning->path().waypoints();
    planning->append_tree_edges(picture.tree_edges);
    for (const ContactEvent& contact : world.contacts()) picture.contacts.push_back(contact.robot);
  }
  return record;
}

}  // namespace replan::experiments
