#include "experiments/scenario/scenario_reader.h"

#include <toml++/toml.h>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include "experiments/scenario/conditions.h"
#include "experiments/scenario/scenario_checks.h"
#include "experiments/scenario/scenario_error.h"
#include "experiments/scenario/scenario_keys.h"
#include "experiments/scenario/toml_value.h"
#include "planners/core/parameter_check.h"

namespace replan::experiments {

namespace {

namespace fs = std::filesystem;

std::size_t line_of(const toml::node& node) { return node.source().begin.line; }
std::size_t line_of(const toml::key& key) { return key.source().begin.line; }

std::string describe(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "a single value";
  }
}

constexpr std::string_view conditions_key_name = "conditions";

// Names the key and, for a likely typo, the key meant.
std::string unknown_key(std::string_view name) {
  std::vector<std::string> key_names;
  for (const ScenarioKey& key : scenario_keys()) key_names.emplace_back(key.name);
  const std::string problem = "unknown key '" + std::string(name) + "'";
  if (const auto closest = planners::closest_name(name, key_names)) {
    return problem + " (did you mean '" + *closest + "'?)";
  }
  return problem + " (`replan show-defaults` lists every key)";
}

// A scenario key as the file sets it, kept to be applied in file order.
struct Entry {
  std::string name;
  const toml::node* node;
  std::size_t line;
};

struct SweptValue {
  ScenarioValue value;
  std::size_t line;
};

struct Sweep {
  const ScenarioKey* key;
  std::size_t key_line;
  std::vector<SweptValue> values;
};

class ScenarioFileReader {
 public:
  ScenarioFileReader(const fs::path& file, std::optional<Conditions> conditions)
      : file_(file), directory_(file.parent_path()), conditions_(conditions) {}

  std::vector<Scenario> read() {
    const toml::table root = parse();
    Scenario scenario;
    if (conditions_) apply_conditions(scenario, *conditions_);
    scenario.source = file_;
    scenario.name = file_.stem().string();
    std::vector<Entry> entries;
    std::optional<Sweep> sweep;
    for (const auto& [key, node] : root) {
      if (key == planners_table) {
        read_planners(node, line_of(key), scenario.planner_parameters);
      } else if (key == sweep_table) {
        sweep = read_sweep(node, line_of(key));
      } else {
        collect(std::string(key.str()), node, line_of(key), entries);
      }
    }
    // toml++ keeps a table's keys sorted by name; applying them in file order makes the
    // first problem reported the first one in the file.
    std::ranges::stable_sort(entries, {}, &Entry::line);
    // The preset first, wherever the file puts it: the file's own keys override it.
    // std::stable_partition, not the ranges form: clang 14 cannot instantiate the subrange
    // that one returns with GCC 12's library.
    std::stable_partition(entries.begin(), entries.end(),
                          [](const Entry& entry) { return entry.name == conditions_key_name; });
    for (const Entry& entry : entries) set(scenario, entry);
    if (!sweep) {
      check_conflicts(scenario);
      return {std::move(scenario)};
    }
    return expand(scenario, *sweep);
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
    throw ScenarioError(file_.string(), line, problem);
  }

  toml::table parse() const {
    std::ifstream in(file_);
    if (!in) fail(0, "cannot open the file");
    try {
      return toml::parse(in, file_.string());
    } catch (const toml::parse_error& error) {
      fail(error.source().begin.line, std::string(error.description()));
    }
  }

  // Flattens the tables of keys ([moving]) into dotted names.
  void collect(const std::string& name, const toml::node& node, std::size_t line, std::vector<Entry>& entries) const {
    const toml::table* table = node.as_table();
    if (!table || !is_key_table(name)) {
      entries.push_back({name, &node, line});
      return;
    }
    for (const auto& [key, child] : *table) collect(name + "." + std::string(key.str()), child, line_of(key), entries);
  }

  void set(Scenario& scenario, const Entry& entry) {
    const ScenarioKey* key = find_scenario_key(entry.name);
    if (!key) {
      if (is_key_table(entry.name)) fail(entry.line, "'" + entry.name + "' must be a table ([" + entry.name + "])");
      fail(entry.line, unknown_key(entry.name));
    }
    const std::optional<ScenarioValue> value = single_value(*entry.node);
    if (!value) fail(entry.line, entry.name + " must be a single value, got " + describe(*entry.node));
    assign(scenario, *key, *value, entry.line);
  }

  void assign(Scenario& scenario, const ScenarioKey& key, const ScenarioValue& value, std::size_t line) {
    if (const std::optional<std::string> problem = key.assign(scenario, value, directory_)) {
      fail(line, std::string(key.name) + " " + *problem);
    }
    lines_[key.name] = line;
  }

  void read_planners(const toml::node& node, std::size_t line, std::map<std::string, PlannerParameters>& out) const {
    const std::string prefix = std::string(planners_table) + ".";
    const toml::table* planners = node.as_table();
    if (!planners) fail(line, std::string(planners_table) + " must hold [" + prefix + "NAME] tables of parameters");
    for (const auto& [planner, parameters_node] : *planners) {
      const std::string planner_name = prefix + std::string(planner.str());
      const toml::table* parameters = parameters_node.as_table();
      if (!parameters) fail(line_of(planner), planner_name + " must be a table of parameters ([" + planner_name + "])");
      PlannerParameters& settings = out[std::string(planner.str())];
      for (const auto& [parameter, value_node] : *parameters) {
        const std::optional<ScenarioValue> value = single_value(value_node);
        if (!value) {
          fail(line_of(parameter), planner_name + "." + std::string(parameter.str()) + " must be a single value, got " +
                                       describe(value_node));
        }
        settings[std::string(parameter.str())] = {*value, line_of(parameter)};
      }
    }
  }

  Sweep read_sweep(const toml::node& node, std::size_t line) const {
    const std::string name(sweep_table);
    const toml::table* table = node.as_table();
    if (!table) fail(line, name + " must be a table ([" + name + "]) of key and values");
    const toml::node* key_node = nullptr;
    const toml::node* values_node = nullptr;
    for (const auto& [entry, child] : *table) {
      if (entry == "key") {
        key_node = &child;
      } else if (entry == "values") {
        values_node = &child;
      } else {
        fail(line_of(entry),
             "unknown key '" + name + "." + std::string(entry.str()) + "' (a sweep has key and values)");
      }
    }
    if (!key_node) fail(line, name + " needs key = \"KEY\", the key it varies");
    if (!values_node) fail(line, name + " needs values = [...], the values it gives the key");
    const auto* key_name = key_node->as_string();
    if (!key_name) fail(line_of(*key_node), name + ".key must be a string, got " + describe(*key_node));
    const ScenarioKey* key = find_scenario_key(key_name->get());
    if (!key) fail(line_of(*key_node), name + " over an " + unknown_key(key_name->get()));
    const toml::array* values = values_node->as_array();
    if (!values) fail(line_of(*values_node), name + ".values must be an array, got " + describe(*values_node));
    if (values->empty()) fail(line_of(*values_node), name + ".values is empty");
    Sweep sweep{key, line_of(*key_node), {}};
    for (const toml::node& value_node : *values) {
      const std::optional<ScenarioValue> value = single_value(value_node);
      if (!value) fail(line_of(value_node), name + ".values must hold single values, got " + describe(value_node));
      sweep.values.push_back({*value, line_of(value_node)});
    }
    return sweep;
  }

  std::vector<Scenario> expand(const Scenario& base, const Sweep& sweep) {
    const std::string key_name(sweep.key->name);
    if (const auto set = lines_.find(sweep.key->name); set != lines_.end()) {
      fail(sweep.key_line, key_name + " is swept here and also set on line " + std::to_string(set->second));
    }
    if (key_name == conditions_key_name) {
      // A swept preset is applied after the file's keys and would undo the preset keys it sets.
      for (const std::string_view preset_key :
           {"robot_speed", "work_per_tick", "work.collision_check", "work.cell_walked", "work.rectangle_tested",
            "work.lookup", "work.point_visited"}) {
        if (const auto set = lines_.find(preset_key); set != lines_.end()) {
          fail(sweep.key_line, key_name + " is swept here, which would override " + std::string(preset_key) +
                                   " set on line " + std::to_string(set->second));
        }
      }
    }
    std::vector<Scenario> scenarios;
    std::set<std::string> suffixes;
    for (const auto& [value, line] : sweep.values) {
      const auto* text = std::get_if<std::string>(&value);
      const std::string suffix = text ? *text : to_toml(value);
      if (!suffixes.insert(suffix).second) {
        fail(line, std::string(sweep_table) + " repeats the value " + to_toml(value));
      }
      Scenario scenario = base;
      assign(scenario, *sweep.key, value, line);
      scenario.name = base.name + "-" + suffix;
      check_conflicts(scenario);
      scenarios.push_back(std::move(scenario));
    }
    return scenarios;
  }

  // Blames the line where the conflict became visible: the last of its keys in the file.
  void check_conflicts(const Scenario& scenario) const {
    if (const std::optional<ScenarioConflict> conflict = find_conflict(scenario)) {
      fail(blamed_line(*conflict), conflict->problem);
    }
    const SanityReport sanity = check_scenario_sanity(scenario);
    if (sanity.refusal) fail(blamed_line(*sanity.refusal), sanity.refusal->problem);
    for (const ScenarioConflict& warning : sanity.warnings) {
      std::cerr << "replan: warning: " << ScenarioError(file_.string(), blamed_line(warning), warning.problem).what()
                << '\n';
    }
  }

  std::size_t blamed_line(const ScenarioConflict& conflict) const {
    std::size_t line = 0;
    for (const std::string_view key : conflict.keys) {
      if (const auto set = lines_.find(key); set != lines_.end()) line = std::max(line, set->second);
    }
    return line;
  }

  const fs::path& file_;
  fs::path directory_;
  std::optional<Conditions> conditions_;
  std::map<std::string_view, std::size_t> lines_;  // where each key was set
};

}  // namespace

std::vector<Scenario> read_scenarios(const fs::path& file, std::optional<Conditions> conditions) {
  return ScenarioFileReader(file, conditions).read();
}

}  // namespace replan::experiments
