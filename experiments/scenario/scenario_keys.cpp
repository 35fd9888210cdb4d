#include "experiments/scenario/scenario_keys.h"

#include "experiments/scenario/conditions.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <system_error>
#include <type_traits>
#include <utility>
#include <variant>

namespace replan::experiments {

namespace {

namespace fs = std::filesystem;

using Problem = std::optional<std::string>;

std::string format_double(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), result.ptr);
  // TOML reads "150" as an integer; a float needs a fraction or an exponent.
  if (std::isfinite(value) && text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string quote(std::string_view text) {
  std::string quoted = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      std::array<char, 8> escape{};
      std::snprintf(escape.data(), escape.size(), "\\u%04x", static_cast<unsigned>(byte));
      quoted += escape.data();
    } else {
      quoted += c;
    }
  }
  return quoted + "\"";
}

std::string kind_of(const ScenarioValue& value) {
  static constexpr std::array<std::string_view, std::variant_size_v<ScenarioValue>> kinds = {"a boolean", "an integer",
                                                                                             "a float", "a string"};
  return std::string(kinds[value.index()]);
}

std::optional<double> as_number(const ScenarioValue& value) {
  if (const auto* integer = std::get_if<std::int64_t>(&value)) return static_cast<double>(*integer);
  if (const auto* real = std::get_if<double>(&value)) return *real;
  return std::nullopt;
}

std::optional<std::string> number_text(double value) { return format_double(value); }
std::optional<std::string> number_text(const std::optional<double>& value) {
  if (!value) return std::nullopt;
  return format_double(*value);
}

std::optional<std::string> path_text(const fs::path& path) {
  if (path.empty()) return std::nullopt;
  return quote(path.string());
}
std::optional<std::string> path_text(const std::optional<fs::path>& path) {
  if (!path) return std::nullopt;
  return quote(path->string());
}

// The keys' shapes. `access` is a generic lambda returning the field of a Scenario, so the
// same accessor serves both to store (Scenario&) and to show (const Scenario&).

enum class Sign { non_negative, positive };

// Bounds that keep a run finite in time and memory, each far beyond the thesis's settings
// (6000 ticks, 50 obstacles, 100 runs, a 0.05 s tick).
constexpr double max_wall_seconds_per_tick = 1e6;
constexpr std::int64_t max_runs = 1'000'000;
constexpr std::int64_t max_moving_count = 10'000;
constexpr std::int64_t max_ticks = 10'000'000;
constexpr std::int64_t max_turns_per_tick = 1000;

template <typename Access>
ScenarioKey number_key(std::string_view name, Sign sign, Access access, std::string_view meaning,
                       std::string_view unset_example = {}, double at_most = std::numeric_limits<double>::infinity()) {
  return {name, meaning,
          [sign, at_most, access](Scenario& scenario, const ScenarioValue& value, const fs::path&) -> Problem {
            const std::optional<double> number = as_number(value);
            if (!number) return "must be a number, got " + kind_of(value);
            const bool fits = sign == Sign::positive ? *number > 0 : *number >= 0;
            if (!std::isfinite(*number) || !fits) {
              return std::string("must be a finite number ") + (sign == Sign::positive ? "> 0" : ">= 0") + ", got " +
                     to_toml(value);
            }
            if (*number > at_most) return "must be at most " + format_double(at_most) + ", got " + to_toml(value);
            access(scenario) = *number;
            return std::nullopt;
          },
          [access](const Scenario& scenario) { return number_text(access(scenario)); }, unset_example};
}

template <typename Access>
ScenarioKey integer_key(std::string_view name, std::int64_t min, Access access, std::string_view meaning,
                        std::int64_t max = std::numeric_limits<std::int64_t>::max()) {
  return {name,
          meaning,
          [min, max, access](Scenario& scenario, const ScenarioValue& value, const fs::path&) -> Problem {
            const auto* integer = std::get_if<std::int64_t>(&value);
            if (!integer) return "must be an integer, got " + kind_of(value);
            if (*integer < min) return "must be an integer >= " + std::to_string(min) + ", got " + to_toml(value);
            if (*integer > max) return "must be at most " + std::to_string(max) + ", got " + to_toml(value);
            using Field = std::remove_cvref_t<decltype(access(scenario))>;
            if (!std::in_range<Field>(*integer)) {
              return "must be at most " + std::to_string(std::numeric_limits<Field>::max()) + ", got " + to_toml(value);
            }
            access(scenario) = static_cast<Field>(*integer);
            return std::nullopt;
          },
          [access](const Scenario& scenario) -> std::optional<std::string> { return std::to_string(access(scenario)); },
          {}};
}

// An enumeration written as the names to_string() gives its `choices`.
template <typename Enum, std::size_t count, typename Access>
ScenarioKey choice_key(std::string_view name, std::array<Enum, count> choices, Access access,
                       std::string_view meaning) {
  return {
      name,
      meaning,
      [choices, access](Scenario& scenario, const ScenarioValue& value, const fs::path&) -> Problem {
        const auto* text = std::get_if<std::string>(&value);
        if (!text) return "must be a string, got " + kind_of(value);
        std::string names;
        for (const Enum choice : choices) {
          if (*text == to_string(choice)) {
            access(scenario) = choice;
            return std::nullopt;
          }
          names += (names.empty() ? "" : ", ") + quote(to_string(choice));
        }
        return "must be one of " + names + "; got " + to_toml(value);
      },
      [access](const Scenario& scenario) -> std::optional<std::string> { return quote(to_string(access(scenario))); },
      {}};
}

// A file named relative to the scenario file, stored resolved; it must exist.
template <typename Access>
ScenarioKey file_key(std::string_view name, Access access, std::string_view meaning, std::string_view unset_example) {
  return {name, meaning,
          [access](Scenario& scenario, const ScenarioValue& value, const fs::path& directory) -> Problem {
            const auto* text = std::get_if<std::string>(&value);
            if (!text) return "must be a string, got " + kind_of(value);
            if (text->empty()) return "must name a file, got \"\"";
            const fs::path path = (directory / *text).lexically_normal();
            std::error_code ignored;
            if (!fs::is_regular_file(path, ignored)) return "names no existing file: '" + path.string() + "'";
            access(scenario) = path;
            return std::nullopt;
          },
          [access](const Scenario& scenario) { return path_text(access(scenario)); }, unset_example};
}

// The preset: choosing it sets its keys; the reader applies it before any other key of the
// file, so a key the file sets keeps the file's value.
ScenarioKey conditions_key() {
  constexpr std::array choices = {Conditions::today, Conditions::thesis};
  ScenarioKey key = choice_key(
      "conditions", choices, [](auto& s) -> auto& { return s.conditions; },
      "The machine planning runs on, a preset of robot_speed, work_per_tick and the work weights: today (the "
      "default: a check or a look-up is one unit, 2,000 a tick, the budget never binds) or thesis (a check costs "
      "the grid cells it walks and the rectangles it tests, a look-up the points it visits, in microseconds of the "
      "thesis's machine fitted to its tables 4.1 to 4.5, 50,000 a 50 ms tick, and the robot at 165 units/s so that "
      "no thesis mean time beats our shortest path). Keys the file sets override the preset's.");
  key.assign = [chosen = key.assign](Scenario& scenario, const ScenarioValue& value,
                                     const fs::path& directory) -> Problem {
    if (Problem problem = chosen(scenario, value, directory)) return problem;
    apply_conditions(scenario, scenario.conditions);
    return std::nullopt;
  };
  return key;
}

ScenarioKey name_key() {
  return {"name",
          "The scenario's name in results; unset, the scenario file's name without its extension. A [sweep] appends "
          "-VALUE to it.",
          [](Scenario& scenario, const ScenarioValue& value, const fs::path&) -> Problem {
            const auto* text = std::get_if<std::string>(&value);
            if (!text) return "must be a string, got " + kind_of(value);
            if (text->empty()) return "must not be empty";
            scenario.name = *text;
            return std::nullopt;
          },
          [](const Scenario& scenario) -> std::optional<std::string> {
            if (scenario.name.empty()) return std::nullopt;
            return quote(scenario.name);
          },
          "\"office-dynamic\""};
}

std::vector<ScenarioKey> make_scenario_keys() {
  constexpr std::array environments = {Environment::static_map, Environment::dynamic, Environment::partially_known,
                                       Environment::unknown};
  constexpr std::array clocks = {ClockMode::work, ClockMode::wall_clock};
  constexpr std::array contact_rules = {ContactRule::counted, ContactRule::stop, ContactRule::fail};
  constexpr std::array indices = {geometry::NearestNeighborsKind::brute_force, geometry::NearestNeighborsKind::kd_tree,
                                  geometry::NearestNeighborsKind::logarithmic,
                                  geometry::NearestNeighborsKind::bucket_grid};
  return {
      name_key(),
      conditions_key(),
      file_key(
          "map", [](auto& s) -> auto& { return s.map; },
          "The map file (replan text map, PBM or MovingAI .map), relative to this file. Unset, there is no map to run.",
          "\"../maps/office.rmap\""),
      choice_key(
          "environment", environments, [](auto& s) -> auto& { return s.environment; },
          "The thesis's settings (section 4.1): static (every obstacle known, nothing moves), dynamic (moving "
          "obstacles, always visible), partially-known (the map's hidden obstacles appear when sensed) or unknown "
          "(every obstacle appears when sensed). Static is the baseline with nothing to discover."),
      number_key(
          "robot_speed", Sign::positive, [](auto& s) -> auto& { return s.robot_speed; },
          "Robot speed, map units per simulated second: at 150, map 1's shortest path (about 930 units) takes 6.2 s "
          "of driving, a little under the thesis's best mean time there (6.62 s, planning included)."),
      number_key(
          "robot_half_size", Sign::non_negative, [](auto& s) -> auto& { return s.robot_half_size; },
          "Half the side of the square robot, overriding the map's; unset, the map's (5 in the thesis's maps).", "5.0"),
      number_key(
          "sensor_range", Sign::non_negative, [](auto& s) -> auto& { return s.sensor_range; },
          "Hidden obstacles appear when their rectangle comes within this distance of the robot's centre: six robot "
          "widths, enough to replan before reaching them at top speed (0.4 s) and short enough to force replans."),
      number_key(
          "tick_seconds", Sign::positive, [](auto& s) -> auto& { return s.tick_seconds; },
          "Simulated seconds per tick: at 0.05 the robot moves 7.5 units a tick, under a robot width, so no thin "
          "wall is skipped between two checks, and a moving obstacle at most 4.1 units."),
      choice_key(
          "clock", clocks, [](auto& s) -> auto& { return s.clock; },
          "What limits planning in a tick: work (the default, deterministic: a budget of collision checks and "
          "look-ups, so a run repeats on any machine) or wall-clock (real time, as in the thesis; overruns stall the "
          "robot)."),
      number_key(
          "work_per_tick", Sign::positive, [](auto& s) -> auto& { return s.work_per_tick; },
          "Work units per tick in work mode, one per collision check or look-up: about what a thesis-era machine did "
          "in a 50 ms tick, and enough for the RRT-Connect variant to connect map 1 in a few ticks."),
      number_key(
          "work.collision_check", Sign::non_negative, [](auto& s) -> auto& { return s.work_weights.collision_check; },
          "Work units a collision check costs in itself: 1 today, 0 under the thesis's conditions, where its "
          "primitive work is what costs."),
      number_key(
          "work.cell_walked", Sign::non_negative, [](auto& s) -> auto& { return s.work_weights.cell_walked; },
          "Work units per grid cell a collision check reads (static and moving grids): 0 today; under the thesis's "
          "conditions the fitted microseconds of its machine (thesis-cost-fit.md)."),
      number_key(
          "work.rectangle_tested", Sign::non_negative, [](auto& s) -> auto& { return s.work_weights.rectangle_tested; },
          "Work units per rectangle (static or moving) a collision check tests: 0 today; fitted under the thesis's "
          "conditions."),
      number_key(
          "work.lookup", Sign::non_negative, [](auto& s) -> auto& { return s.work_weights.lookup; },
          "Work units a nearest-neighbour look-up costs in itself: 1 today, 0 under the thesis's conditions."),
      number_key(
          "work.point_visited", Sign::non_negative, [](auto& s) -> auto& { return s.work_weights.point_visited; },
          "Work units per stored point whose distance a look-up computes: 0 today; fitted under the thesis's "
          "conditions."),
      number_key(
          "wall_seconds_per_tick", Sign::positive, [](auto& s) -> auto& { return s.wall_seconds_per_tick; },
          "Real seconds of planning per tick in wall-clock mode: the tick itself. At most 10^6, far below where "
          "std::chrono's nanosecond clock overflows (about 9.2e9 s).",
          {}, max_wall_seconds_per_tick),
      number_key(
          "cutoff_seconds", Sign::positive, [](auto& s) -> auto& { return s.cutoff_seconds; },
          "A run that has not reached the goal after this many simulated seconds fails: the thesis's five minutes "
          "(section 4.3)."),
      choice_key(
          "contact", contact_rules, [](auto& s) -> auto& { return s.contact; },
          "What touching an obstacle does: counted (the default and the thesis's reading, section 4.3: only the "
          "contact counters move), stop (the robot stands still for contact_stop_seconds while the world moves on "
          "and the planner keeps planning) or fail (the run ends at the first contact, as a failure)."),
      number_key(
          "contact_stop_seconds", Sign::positive, [](auto& s) -> auto& { return s.contact_stop_seconds; },
          "With contact = \"stop\": simulated seconds the robot stands still after each new contact; a second is "
          "about what a robot takes to stop, check itself and start again."),
      integer_key(
          "runs", 1, [](auto& s) -> auto& { return s.runs; },
          "Runs per planner: 100, as in the thesis (section 4.3); at most 10^6.", max_runs),
      integer_key(
          "seed", 0, [](auto& s) -> auto& { return s.seed; },
          "The seed of every random stream, which also depends on the run index, so any run can be repeated."),
      choice_key(
          "nearest_neighbors", indices, [](auto& s) -> auto& { return s.nearest_neighbors; },
          "The planners' nearest-neighbour index: brute-force (a scan), kd-tree (rebuilt after insertions) or "
          "logarithmic (Atramentov and LaValle's vector of static kd-trees, made for trees that grow a node at a "
          "time) or bucket-grid (a uniform grid of buckets over the points, for 2D trees of up to a few thousand "
          "nodes). All four give the same answers; only the cost differs."),
      integer_key(
          "moving.count", 0, [](auto& s) -> auto& { return s.moving.count; },
          "Moving obstacles, in a dynamic environment only: the thesis's dynamic setting has 30 (section 4.1.1); at "
          "most 10^4, each one a square moved and checked every tick.",
          max_moving_count),
      number_key(
          "moving.half_size", Sign::positive, [](auto& s) -> auto& { return s.moving.half_size; },
          "Half the side of each moving square: 10 x 10, \"the same size of the robot\" (section 4.1.1)."),
      number_key(
          "moving.min_speed_fraction", Sign::non_negative, [](auto& s) -> auto& { return s.moving.min_speed_fraction; },
          "Slowest moving-obstacle speed, as a fraction of the robot's; speeds are drawn uniformly between the two "
          "fractions, 10 % to 55 % in the thesis (section 4.1.1)."),
      number_key(
          "moving.max_speed_fraction", Sign::non_negative, [](auto& s) -> auto& { return s.moving.max_speed_fraction; },
          "Fastest moving-obstacle speed, as a fraction of the robot's (55 % in the thesis)."),
      number_key(
          "moving.speed_scale", Sign::non_negative, [](auto& s) -> auto& { return s.moving.speed_scale; },
          "Both speed fractions are multiplied by this: 1 keeps the thesis's 10 % to 55 %; the sensitivity sweep "
          "varies it to see where a verdict turns. At most 10, where the fastest obstacle does 5.5 robot speeds and "
          "a tick's step (41 units at the defaults) is already four obstacle widths.",
          {}, 10),
      number_key(
          "moving.mean_run_seconds", Sign::positive, [](auto& s) -> auto& { return s.moving.mean_run_seconds; },
          "Mean simulated seconds between an obstacle's random heading changes (exponentially distributed): about a "
          "robot-width of travel at the slowest speed, so motion looks unpredictable."),
      file_key(
          "moving.positions", [](auto& s) -> auto& { return s.moving.positions; },
          "Where the moving obstacles start: a file of `x y half_size` lines (data/maps/*-dynamic.moving.txt holds "
          "the thesis's figures), relative to this file. Obstacles beyond its count, or all when unset, start at "
          "random free positions.",
          "\"../maps/office-dynamic.moving.txt\""),
  };
}

}  // namespace

const std::vector<ScenarioKey>& scenario_keys() {
  static const std::vector<ScenarioKey> keys = make_scenario_keys();
  return keys;
}

const ScenarioKey* find_scenario_key(std::string_view name) {
  const auto& keys = scenario_keys();
  const auto found = std::ranges::find(keys, name, &ScenarioKey::name);
  return found == keys.end() ? nullptr : &*found;
}

bool is_key_table(std::string_view name) {
  return std::ranges::any_of(scenario_keys(), [name](const ScenarioKey& key) {
    return key.name.size() > name.size() && key.name.starts_with(name) && key.name[name.size()] == '.';
  });
}

std::optional<ScenarioConflict> find_conflict(const Scenario& scenario) {
  const MovingObstacles& moving = scenario.moving;
  if (moving.min_speed_fraction > moving.max_speed_fraction) {
    return ScenarioConflict{{"moving.min_speed_fraction", "moving.max_speed_fraction"},
                            "moving.min_speed_fraction " + format_double(moving.min_speed_fraction) +
                                " exceeds moving.max_speed_fraction " + format_double(moving.max_speed_fraction)};
  }
  if (scenario.cutoff_seconds / scenario.tick_seconds > static_cast<double>(max_ticks)) {
    return ScenarioConflict{{"cutoff_seconds", "tick_seconds"},
                            "cutoff_seconds " + format_double(scenario.cutoff_seconds) + " at tick_seconds " +
                                format_double(scenario.tick_seconds) + " is more than " + std::to_string(max_ticks) +
                                " ticks a run"};
  }
  if (moving.count > 0 && scenario.tick_seconds / moving.mean_run_seconds > static_cast<double>(max_turns_per_tick)) {
    return ScenarioConflict{{"moving.mean_run_seconds", "tick_seconds"},
                            "moving.mean_run_seconds " + format_double(moving.mean_run_seconds) + " is under 1/" +
                                std::to_string(max_turns_per_tick) + " of tick_seconds " +
                                format_double(scenario.tick_seconds) +
                                ": each obstacle would draw that many heading changes a tick"};
  }
  if (moving.count > 0 && scenario.environment != Environment::dynamic) {
    return ScenarioConflict{{"moving.count", "environment"},
                            "moving.count is " + std::to_string(moving.count) + " but environment is " +
                                quote(to_string(scenario.environment)) +
                                ": only a \"dynamic\" environment has moving obstacles"};
  }
  return std::nullopt;
}

std::string to_toml(const ScenarioValue& value) {
  if (const auto* boolean = std::get_if<bool>(&value)) return *boolean ? "true" : "false";
  if (const auto* integer = std::get_if<std::int64_t>(&value)) return std::to_string(*integer);
  if (const auto* real = std::get_if<double>(&value)) return format_double(*real);
  return quote(std::get<std::string>(value));
}

}  // namespace replan::experiments
