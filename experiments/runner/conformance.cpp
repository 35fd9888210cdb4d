#include "experiments/runner/conformance.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "experiments/runner/child_process.h"
#include "experiments/scenario/planner_parameters.h"
#include "experiments/scenario/scenario_error.h"
#include "experiments/scenario/scenario_reader.h"
#include "experiments/sim/simulation.h"
#include "geometry/base/number_text.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"
#include "planners/catalogue/make_planner.h"

namespace replan::experiments {
namespace {

// Seeds per thesis map in the static check: a majority of three tolerates one unlucky seed.
constexpr int static_seeds = 3;
// Ticks the robot is held at the start: 5 simulated seconds at the default 20 ticks a second,
// in which every planner of the catalogue offered a path on 30 seeds of each map out of 30.
constexpr int static_ticks = 100;
// Simulated seconds of each closed-loop run: enough for the robot to meet moving obstacles,
// to sense hidden ones and, for the quicker planners, to reach map 1's goal (6.2 s away
// at full speed), short enough to keep the suite quick.
constexpr double closed_loop_seconds = 8;
// Wall-clock seconds a closed-loop run may take before it counts as hung: the catalogue's
// planners need well under one, OMPL's slowest a few.
constexpr int closed_loop_wall_seconds = 60;
// A planner polls its budget between steps (the Budget is OMPL's termination condition as a
// value), so the step under way when the budget runs out is finished, and a path found is
// checked before it is offered: a tick may end beyond its budget by that much. Over 30
// seeds and 60 s runs the catalogue's planners took at most 13 % more (epn, 2259 of 2000);
// a quarter bounds that with room and still fails a planner that works on past its budget.
constexpr double work_slack = 0.25;
// Keeps the static check's planner streams apart from those of simulated runs.
constexpr std::uint64_t static_check_stream = 0xc0f03;

Scenario read_one(const std::filesystem::path& scenarios, const std::string& name) {
  const std::filesystem::path file = scenarios / (name + ".toml");
  std::vector<Scenario> read = read_scenarios(file);
  if (read.size() != 1) {
    throw ScenarioError(file.string(), 0, "holds a sweep; the conformance checks need one scenario");
  }
  Scenario scenario = std::move(read.front());
  scenario.clock = ClockMode::work;  // the budget check is of work
  return scenario;
}

std::string point_text(geometry::Point p) { return "(" + number_text(p.x) + ", " + number_text(p.y) + ")"; }

// The one place this file builds a planner: with the scenario's parameters, its own stream
// for `seed` and a look-up counter of its own.
std::unique_ptr<planners::Planner> build_planner(const planners::PlannerDescription& planner, const Scenario& scenario,
                                                 geometry::LookupCounter& lookups, int seed) {
  return planners::make_planner(planner, Random::stream({static_check_stream, static_cast<std::uint64_t>(seed)}),
                                lookups, resolve_planner_parameters(scenario, planner), scenario.nearest_neighbors);
}

ConformanceCheck check_defaults(const planners::PlannerDescription& planner) {
  for (const planners::ParameterDeclaration& declaration : planner.parameters) {
    const double value = declaration.default_value;
    const auto fail = [&](const std::string& problem) {
      return ConformanceCheck{"defaults", false,
                              "'" + declaration.name + "': default " + number_text(value) + " " + problem};
    };
    if (!(declaration.min <= value && value <= declaration.max)) {
      return fail("outside [" + number_text(declaration.min) + ", " + number_text(declaration.max) + "]");
    }
    if ((declaration.integer || !declaration.choices.empty()) && value != std::floor(value)) {
      return fail("is not whole");
    }
    if (!declaration.choices.empty() && !(value >= 0 && value < static_cast<double>(declaration.choices.size()))) {
      return fail("indexes none of its " + std::to_string(declaration.choices.size()) + " choices");
    }
  }
  return {"defaults", true, std::to_string(planner.parameters.size()) + " parameters, every default within its range"};
}

// The tick that spent the most for its budget.
struct WorstTick {
  double ratio = -1;  // spent / budget
  std::string text = "no tick planned";

  void note(double spent, double budget, const std::string& where) {
    if (spent <= ratio * budget) return;
    ratio = spent / budget;
    text = number_text(spent) + " of " + number_text(budget) + " (" + where + ")";
  }
};

std::string first_problem(const std::string& first, const std::string& another) {
  return first.empty() ? another : first;
}

ConformanceCheck check_static_paths(const planners::PlannerDescription& planner, const std::vector<Scenario>& maps,
                                    std::vector<OfferedPath>& offered, WorstTick& worst) {
  std::string problem;
  int found = 0;
  for (const Scenario& scenario : maps) {
    geometry::MapReadOptions options;
    options.robot_half_size = scenario.robot_half_size;
    const geometry::Map map = geometry::read_map(scenario.map, options);
    if (!map.start || !map.goal) throw ScenarioError(scenario.source.string(), 0, "its map gives no start or goal");
    const geometry::CollisionChecker truth = geometry::make_collision_checker(map, geometry::HiddenObstacles::included);
    for (int seed = 0; seed < static_seeds; ++seed) {
      const std::string where = scenario.name + " seed " + std::to_string(seed);
      try {
        const geometry::CollisionChecker known =
            geometry::make_collision_checker(map, geometry::HiddenObstacles::included);
        geometry::LookupCounter lookups;
        const auto planning = build_planner(planner, scenario, lookups, seed);
        const planners::WorldChanges no_changes;
        const planners::PlanningContext context{*map.start, *map.goal, known, no_changes, 0};
        for (int tick = 0; tick < static_ticks; ++tick) {
          const auto budget = planners::Budget::of_work(scenario.work_per_tick, known, lookups, scenario.work_weights);
          planning->plan(context, budget);
          worst.note(budget.spent(), scenario.work_per_tick, where + " tick " + std::to_string(tick));
          const auto& waypoints = planning->path().waypoints();
          if (waypoints.empty() || waypoints.back() != *map.goal) continue;
          offered.push_back({scenario.source, seed, waypoints});
          ++found;
          if (waypoints.front() != *map.start) {
            problem = first_problem(problem, where + ": a path from " + point_text(waypoints.front()) +
                                                 ", not from the start " + point_text(*map.start));
          }
          for (std::size_t i = 1; i < waypoints.size(); ++i) {
            if (!truth.is_free({waypoints[i - 1], waypoints[i]})) {
              problem = first_problem(problem, where + ": segment " + point_text(waypoints[i - 1]) + " -> " +
                                                   point_text(waypoints[i]) + " is not free");
              break;
            }
          }
          break;
        }
      } catch (const std::exception& error) {
        problem = first_problem(problem, where + ": threw: " + error.what());
      }
    }
  }
  const int tried = static_seeds * static_cast<int>(maps.size());
  const std::string counted = std::to_string(found) + " of " + std::to_string(tried) + " seeds offered a path within " +
                              std::to_string(static_ticks) + " ticks";
  if (!problem.empty()) return {"static-paths", false, problem};
  if (2 * found <= tried) return {"static-paths", false, "only " + counted};
  return {"static-paths", true, counted + ", each free and from start to goal"};
}

// A closed-loop run's outcome as text, sent back from its child process.
struct ClosedLoopRun {
  std::string failure;              // empty when the run ended with a record
  std::string outcome;              // where the robot got to
  std::vector<std::string> fields;  // the record, `column=value` but the CPU seconds
  std::vector<double> tick_work;
};

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

std::string run_in_child(const Scenario& scenario, const planners::PlannerDescription& planner) {
  std::vector<double> tick_work;
  RunOutputs outputs;
  outputs.tick_work = &tick_work;
  std::ostringstream text;
  try {
    const RunRecord record = simulate_run(scenario, planner, 0, outputs);
    text << '\n'
         << scenario.name << ": "
         << (record.time_to_goal ? "at the goal after " + number_text(*record.time_to_goal) + " s"
                                 : "short of the goal after " + number_text(scenario.cutoff_seconds) + " s")
         << ", " << record.contacts << " contacts\n";
    const auto& columns = run_record_columns();
    const auto values = run_record_values(record);
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] != "planning_cpu_seconds") text << columns[i] << '=' << values[i] << '\n';
    }
  } catch (const std::exception& error) {
    text.str("");
    text << scenario.name << " threw: " << one_line(error.what()) << "\n\n";
  }
  text << "work";
  for (const double work : tick_work) text << ' ' << number_text(work);
  return text.str();
}

ClosedLoopRun parse_child_text(const std::string& text) {
  ClosedLoopRun run;
  std::istringstream in(text);
  std::getline(in, run.failure);
  std::getline(in, run.outcome);
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("work")) {
      run.fields.push_back(line);
      continue;
    }
    std::istringstream works(line.substr(4));
    for (double work = 0; works >> work;) run.tick_work.push_back(work);
  }
  return run;
}

// A closed-loop run as `replan experiment` does it, in a child process of its own: a crash
// or a hang fails the check instead of ending the suite, and every run starts from the
// same process state (OMPL's planners draw their seeds from one generator per process).
ClosedLoopRun run_closed_loop(const Scenario& scenario, const planners::PlannerDescription& planner) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::seconds(closed_loop_wall_seconds);
  ChildProcess child([&] { return run_in_child(scenario, planner); }, std::nullopt);
  while (child.read_output()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      child.kill();
      ClosedLoopRun run;
      run.failure = scenario.name + " did not end within " + std::to_string(closed_loop_wall_seconds) + " s";
      return run;
    }
    pollfd descriptor{child.output_descriptor(), POLLIN, 0};
    ::poll(&descriptor, 1, static_cast<int>(left.count()));
  }
  const ChildEnd end = child.wait();
  ClosedLoopRun run = parse_child_text(child.output());
  if (end.by_signal || end.code != 0) run.failure = scenario.name + " crashed: " + end.describe();
  return run;
}

ConformanceCheck check_deterministic(const Scenario& scenario, const ClosedLoopRun& first,
                                     const ClosedLoopRun& second) {
  // A run that fails the same way twice is deterministic; the closed-loop check fails it.
  if (!first.failure.empty() || !second.failure.empty()) {
    if (first.failure == second.failure) return {"deterministic", true, "the same failure twice: " + first.failure};
    return {"deterministic", false,
            "run 0 twice: " + first_problem(first.failure, "no failure") + " then " +
                first_problem(second.failure, "no failure")};
  }
  for (std::size_t i = 0; i < first.fields.size() && i < second.fields.size(); ++i) {
    if (first.fields[i] != second.fields[i]) {
      return {"deterministic", false, scenario.name + " run 0 twice: " + first.fields[i] + " then " + second.fields[i]};
    }
  }
  return {"deterministic", true, scenario.name + " run 0 twice: the same record"};
}

ConformanceCheck check_closed_loop(const std::vector<const ClosedLoopRun*>& runs) {
  std::string detail;
  for (const ClosedLoopRun* run : runs) {
    if (!run->failure.empty()) return {"closed-loop", false, run->failure};
    detail += (detail.empty() ? "" : "; ") + run->outcome;
  }
  return {"closed-loop", true, detail};
}

}  // namespace

bool ConformanceResult::passed() const {
  for (const ConformanceCheck& check : checks) {
    if (!check.passed) return false;
  }
  return true;
}

ConformanceResult check_conformance(const planners::PlannerDescription& planner,
                                    const std::filesystem::path& scenarios) {
  const std::vector<Scenario> maps{read_one(scenarios, "static-map1"), read_one(scenarios, "static-map2")};
  Scenario dynamic = read_one(scenarios, "dynamic-map1");
  dynamic.cutoff_seconds = closed_loop_seconds;
  Scenario partially_known = read_one(scenarios, "partially-known-map1");
  partially_known.cutoff_seconds = closed_loop_seconds;

  ConformanceResult result;
  result.checks.push_back(check_defaults(planner));

  WorstTick worst;
  result.checks.push_back(check_static_paths(planner, maps, result.offered_paths, worst));

  const ClosedLoopRun dynamic_run = run_closed_loop(dynamic, planner);
  const ClosedLoopRun dynamic_again = run_closed_loop(dynamic, planner);
  const ClosedLoopRun partially_known_run = run_closed_loop(partially_known, planner);
  result.checks.push_back(check_deterministic(dynamic, dynamic_run, dynamic_again));

  for (const auto& [scenario, run] : {std::pair{&dynamic, &dynamic_run}, {&partially_known, &partially_known_run}}) {
    for (std::size_t tick = 0; tick < run->tick_work.size(); ++tick) {
      worst.note(run->tick_work[tick], scenario->work_per_tick, scenario->name + " tick " + std::to_string(tick));
    }
  }
  result.checks.push_back(
      {"work-per-tick", worst.ratio <= 1 + work_slack,
       "most work in a tick: " + worst.text + "; a last step may take " + number_text(100 * work_slack) + " % more"});

  result.checks.push_back(check_closed_loop({&dynamic_run, &partially_known_run}));
  return result;
}

}  // namespace replan::experiments
