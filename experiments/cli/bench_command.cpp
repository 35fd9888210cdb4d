#include "experiments/cli/bench_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "experiments/scenario/planner_parameters.h"
#include "experiments/scenario/scenario_error.h"
#include "experiments/scenario/scenario_reader.h"
#include "geometry/base/csv.h"
#include "geometry/base/number_text.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/collision/penetration.h"
#include "geometry/maps/map_reader.h"
#include "geometry/maps/movingai_map_reader.h"
#include "planners/catalogue/make_planner.h"
#include "planners/catalogue/planner_catalogue.h"

namespace replan::experiments {
namespace {

// The problem as the planners get it, and the scenario whose [planners.NAME] tables and
// nearest-neighbour index they use.
struct Problem {
  std::string name;
  geometry::Map map;
  geometry::Point start, goal;
  Scenario scenario;
};

Problem static_scenario_problem(const std::filesystem::path& file) {
  const std::vector<Scenario> scenarios = read_scenarios(file);
  if (scenarios.size() != 1) throw ScenarioError(file.string(), 0, "holds a sweep; the race needs one scenario");
  const Scenario& scenario = scenarios.front();
  if (scenario.environment != Environment::static_map || scenario.moving.count != 0) {
    throw ScenarioError(file.string(), 0, "is not static; the race runs with every obstacle known and still");
  }
  if (scenario.map.empty()) throw ScenarioError(file.string(), 0, "names no map (the key 'map')");
  geometry::Map map = geometry::read_map(scenario.map, {scenario.robot_half_size, 1});
  if (!map.start || !map.goal) throw ScenarioError(file.string(), 0, "its map gives no start or goal");
  const geometry::Point start = *map.start, goal = *map.goal;
  return {scenario.name, std::move(map), start, goal, scenario};
}

Problem movingai_problem(const std::filesystem::path& file) {
  const auto entries = geometry::read_movingai_scenarios(file);
  if (entries.empty()) throw std::runtime_error(file.string() + ": holds no scenario");
  const geometry::MovingAiScenario& longest = entries.back();
  Scenario scenario;
  scenario.name = file.stem().string();
  scenario.source = file;
  scenario.map = file.parent_path() / longest.map_name;
  geometry::Map map = geometry::read_map(scenario.map);
  const auto refuse = [&](const std::string& problem) { throw ScenarioError(file.string(), longest.line, problem); };
  if (map.bounds.width() != static_cast<double>(longest.width) ||
      map.bounds.height() != static_cast<double>(longest.height)) {
    refuse("the scenario is for a " + std::to_string(longest.width) + "x" + std::to_string(longest.height) +
           " map, but " + scenario.map.string() + " is " + number_text(map.bounds.width()) + "x" +
           number_text(map.bounds.height()));
  }
  const geometry::CollisionChecker walls = geometry::make_collision_checker(map, geometry::HiddenObstacles::included);
  for (const auto& [what, point] : {std::pair{"start", longest.start}, std::pair{"goal", longest.goal}}) {
    if (!walls.is_free(point)) {
      refuse(std::string("the ") + what + " (" + number_text(point.x) + ", " + number_text(point.y) +
             ") is the centre of a blocked cell of " + scenario.map.string());
    }
  }
  return {scenario.name, std::move(map), longest.start, longest.goal, scenario};
}

Problem read_problem(const std::filesystem::path& file) {
  return file.extension() == ".scen" ? movingai_problem(file) : static_scenario_problem(file);
}

struct Contender {
  std::string label;
  const planners::PlannerDescription* planner;
  PlannerParameters overrides;  // from the command line
};

ParameterSetting setting_from_text(const std::string& text) {
  if (text == "true" || text == "false") return {text == "true", 0};
  std::size_t used = 0;
  try {
    const long long integer = std::stoll(text, &used);
    if (used == text.size()) return {static_cast<std::int64_t>(integer), 0};
    const double real = std::stod(text, &used);
    if (used == text.size()) return {real, 0};
  } catch (const std::logic_error&) {
    // not a number: a named choice
  }
  return {text, 0};
}

Contender read_contender(const std::string& label) {
  std::istringstream fields(label);
  std::string name;
  std::getline(fields, name, ',');
  Contender contender{label, planners::find_planner(name), {}};
  if (!contender.planner) throw std::runtime_error("--planner " + label + ": no planner named '" + name + "'");
  for (std::string assignment; std::getline(fields, assignment, ',');) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw std::runtime_error("--planner " + label + ": '" + assignment + "' is not key=value");
    }
    contender.overrides[assignment.substr(0, equals)] = setting_from_text(assignment.substr(equals + 1));
  }
  return contender;
}

// The scenario's settings for the planner, then the command line's; checked by the catalogue.
planners::ParameterValues parameters_for(const Problem& problem, const Contender& contender) {
  Scenario scenario = problem.scenario;
  PlannerParameters& settings = scenario.planner_parameters[contender.planner->name];
  for (const auto& [key, value] : contender.overrides) settings[key] = value;
  if (!contender.overrides.empty()) scenario.source = "--planner " + contender.label;
  return resolve_planner_parameters(scenario, *contender.planner);
}

struct RaceRun {
  int seed = 0;
  bool solved = false;
  bool valid = false;
  double seconds = std::numeric_limits<double>::infinity();  // unsolved runs never finish
  std::uint64_t collision_checks = 0;
  std::uint64_t lookups = 0;
  std::size_t waypoints = 0;
};

bool reaches_goal(const planners::Path& path, geometry::Point start, geometry::Point goal) {
  return path.size() >= 2 && path.front() == start && path.back() == goal;
}

// `known` is the problem's checker, built once per problem rather than once per run: its
// counters restart here, and nothing else in it changes with the questions asked.
RaceRun race(const Problem& problem, const Contender& contender, const planners::ParameterValues& parameters, int seed,
             double timeout_seconds, geometry::CollisionChecker& known, const geometry::PenetrationChecker& exact) {
  known.reset_collision_checks();
  geometry::LookupCounter lookups;
  const planners::WorldChanges no_changes;
  const planners::PlanningContext context{problem.start, problem.goal, known, no_changes, 0};

  RaceRun run;
  run.seed = seed;
  const auto started = std::chrono::steady_clock::now();
  const auto deadline = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(timeout_seconds));
  const std::unique_ptr<planners::Planner> planner = planners::make_planner(
      *contender.planner, Random::stream({problem.scenario.seed, static_cast<std::uint64_t>(seed), 0xbe7c4}), lookups,
      parameters, problem.scenario.nearest_neighbors);
  while (!reaches_goal(planner->path(), problem.start, problem.goal) && std::chrono::steady_clock::now() < deadline) {
    planner->plan(context, planners::Budget::of_wall_clock(deadline - std::chrono::steady_clock::now()));
  }
  const auto finished = std::chrono::steady_clock::now();
  run.collision_checks = known.collision_checks();
  run.lookups = lookups.lookups;
  const planners::Path& path = planner->path();
  run.solved = reaches_goal(path, problem.start, problem.goal);
  if (!run.solved) return run;
  run.seconds = std::chrono::duration<double>(finished - started).count();
  run.waypoints = path.size();
  run.valid = true;
  for (std::size_t i = 1; i < path.size() && run.valid; ++i) {
    run.valid = exact.penetrations({path.waypoints()[i - 1], path.waypoints()[i]}).empty();
  }
  return run;
}

// Not statistics.h's median: unsolved runs are +inf here, and its interpolation gives NaN
// between two of them where the median is "unsolved".
template <typename Value>
double median(std::vector<Value> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? static_cast<double>(values[middle])
                                : (static_cast<double>(values[middle - 1]) + static_cast<double>(values[middle])) / 2;
}

std::string shown(double value, int decimals) {
  if (std::isnan(value)) return "-";
  if (std::isinf(value)) return "unsolved";
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

struct Summary {
  int solved = 0;
  int invalid = 0;
  double median_seconds = 0;
  double median_checks = 0;
  double median_lookups = 0;
};

Summary summarise(const std::vector<RaceRun>& runs) {
  Summary summary;
  std::vector<double> seconds;
  std::vector<std::uint64_t> checks, lookups;
  for (const RaceRun& run : runs) {
    seconds.push_back(run.seconds);
    if (!run.solved) continue;
    ++summary.solved;
    if (!run.valid) ++summary.invalid;
    checks.push_back(run.collision_checks);
    lookups.push_back(run.lookups);
  }
  summary.median_seconds = median(seconds);
  summary.median_checks = median(checks);
  summary.median_lookups = median(lookups);
  return summary;
}

}  // namespace

void run_bench(const BenchOptions& options, std::ostream& out) {
  if (options.problems.empty()) throw std::runtime_error("bench: name at least one problem");
  if (options.planners.empty()) throw std::runtime_error("bench: name at least one planner");
  std::vector<Problem> problems;
  for (const auto& file : options.problems) problems.push_back(read_problem(file));
  std::vector<Contender> contenders;
  for (const std::string& label : options.planners) contenders.push_back(read_contender(label));
  std::vector<std::vector<planners::ParameterValues>> parameters;
  for (const Problem& problem : problems) {
    auto& row = parameters.emplace_back();
    for (const Contender& contender : contenders) row.push_back(parameters_for(problem, contender));
  }
  std::optional<std::ofstream> runs_file;
  if (options.runs) {
    runs_file.emplace(*options.runs);
    if (!*runs_file) throw std::runtime_error(options.runs->string() + ": cannot be written");
    *runs_file << csv_line(
        {"problem", "planner", "seed", "solved", "valid", "seconds", "collision_checks", "lookups", "waypoints"});
  }

  out << "Time to first solution, median over " << options.seeds << " seeds (unsolved runs count as never "
      << "finishing); C.C. and N.N. are medians per solution; ratio = " << contenders.front().label
      << "'s median / this planner's median.\n\n";
  out << "| problem | planner | solved | invalid paths | median ms | ratio | C.C. | N.N. |\n";
  out << "|---|---|---|---|---|---|---|---|\n";
  for (std::size_t p = 0; p < problems.size(); ++p) {
    geometry::CollisionChecker known =
        geometry::make_collision_checker(problems[p].map, geometry::HiddenObstacles::included);
    const geometry::PenetrationChecker exact(problems[p].map);
    std::vector<Summary> summaries;
    for (std::size_t c = 0; c < contenders.size(); ++c) {
      std::vector<RaceRun> runs;
      for (int seed = 0; seed < options.seeds; ++seed) {
        runs.push_back(race(problems[p], contenders[c], parameters[p][c], seed, options.timeout_seconds, known, exact));
        if (runs_file) {
          const RaceRun& run = runs.back();
          *runs_file << csv_line({problems[p].name, contenders[c].label, std::to_string(seed),
                                  run.solved ? "true" : "false", run.solved ? (run.valid ? "true" : "false") : "",
                                  run.solved ? number_text(run.seconds) : "", std::to_string(run.collision_checks),
                                  std::to_string(run.lookups), run.solved ? std::to_string(run.waypoints) : ""});
        }
      }
      summaries.push_back(summarise(runs));
      const Summary& summary = summaries.back();
      out << "| " << problems[p].name << " | " << contenders[c].label << " | " << summary.solved << '/' << options.seeds
          << " | " << summary.invalid << " | " << shown(summary.median_seconds * 1000, 3) << " | "
          << shown(summaries.front().median_seconds / summary.median_seconds, 2) << " | "
          << shown(summary.median_checks, 0) << " | " << shown(summary.median_lookups, 0) << " |\n";
    }
  }
}

}  // namespace replan::experiments
