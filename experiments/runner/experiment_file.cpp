#include "experiments/runner/experiment_file.h"

#include <toml++/toml.h>
#include <algorithm>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include "experiments/scenario/planner_parameters.h"
#include "experiments/scenario/scenario_error.h"
#include "experiments/scenario/scenario_reader.h"
#include "planners/catalogue/plugin_loader.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view known_keys = "name, scenarios, planners, plugins, runs, conditions and replays";

std::size_t line_of(const toml::node& node) { return node.source().begin.line; }

class ExperimentFileReader {
 public:
  explicit ExperimentFileReader(const fs::path& file) { experiment_.file = fs::absolute(file).lexically_normal(); }

  ExperimentFile read() {
    experiment_.name = experiment_.file.stem().string();
    const toml::table root = parse();
    // toml++ keeps keys sorted by name; reading them in file order reports the first
    // problem in the file first.
    std::vector<std::pair<std::string, const toml::node*>> entries;
    for (const auto& [key, node] : root) entries.emplace_back(std::string(key.str()), &node);
    std::ranges::sort(entries, {}, [](const auto& entry) { return line_of(*entry.second); });
    const toml::array* scenario_files = nullptr;
    std::optional<std::int64_t> runs;
    // Before the planners, which may name the plugins' planners wherever the key stands.
    if (const toml::node* plugins = root.get("plugins")) load_plugins(nonempty_array(*plugins, "plugins"));
    const toml::node* replays = nullptr;
    std::optional<Conditions> conditions;
    for (const auto& [key, node] : entries) {
      if (key == "plugins") continue;
      if (key == "name") {
        experiment_.name = string_value(*node, key);
      } else if (key == "scenarios") {
        scenario_files = &nonempty_array(*node, key);
      } else if (key == "planners") {
        read_planners(nonempty_array(*node, key));
      } else if (key == "runs") {
        const auto* integer = node->as_integer();
        if (!integer || integer->get() < 1 || integer->get() > std::numeric_limits<int>::max()) {
          fail(line_of(*node), "runs must be a positive integer");
        }
        runs = integer->get();
      } else if (key == "replays") {
        replays = node;
      } else if (key == "conditions") {
        conditions = read_conditions(*node);
      } else {
        fail(line_of(*node), "unknown key '" + key + "' (an experiment file has " + std::string(known_keys) + ")");
      }
    }
    if (!scenario_files) fail(0, "needs scenarios = [\"FILE.toml\", ...], the scenario files to run");
    if (experiment_.planners.empty()) fail(0, "needs planners = [\"NAME\", ...] (replan list-planners lists them)");
    read_scenario_files(*scenario_files, runs, conditions);
    if (replays) read_replays(*replays);
    return std::move(experiment_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
    throw ScenarioError(experiment_.file.string(), line, problem);
  }

  toml::table parse() {
    std::ifstream in(experiment_.file, std::ios::binary);
    if (!in) fail(0, "cannot open the file");
    experiment_.contents.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    try {
      return toml::parse(experiment_.contents, experiment_.file.string());
    } catch (const toml::parse_error& error) {
      fail(error.source().begin.line, std::string(error.description()));
    }
  }

  std::string string_value(const toml::node& node, const std::string& key) const {
    const auto* text = node.as_string();
    if (!text) fail(line_of(node), key + " must be a string");
    return text->get();
  }

  const toml::array& nonempty_array(const toml::node& node, const std::string& key) const {
    const toml::array* array = node.as_array();
    if (!array) fail(line_of(node), key + " must be an array of strings");
    if (array->empty()) fail(line_of(node), key + " is empty");
    return *array;
  }

  void load_plugins(const toml::array& files) {
    for (const toml::node& node : files) {
      const fs::path file = (experiment_.file.parent_path() / string_value(node, "plugins")).lexically_normal();
      try {
        planners::load_plugin(file);
      } catch (const std::runtime_error& refused) {
        fail(line_of(node), refused.what());
      }
    }
  }

  void read_planners(const toml::array& names) {
    for (const toml::node& node : names) {
      const std::string name = string_value(node, "planners");
      const planners::PlannerDescription* planner = nullptr;
      try {
        planner = planners::find_planner(name);
      } catch (const std::invalid_argument& unavailable) {  // an ompl: name OMPL does not offer here
        fail(line_of(node), unavailable.what());
      }
      if (!planner) fail(line_of(node), "no planner named '" + name + "' (replan list-planners lists them)");
      if (std::ranges::find(experiment_.planners, planner) != experiment_.planners.end()) {
        fail(line_of(node), "planners names '" + name + "' twice");
      }
      experiment_.planners.push_back(planner);
    }
  }

  Conditions read_conditions(const toml::node& node) const {
    const std::string name = string_value(node, "conditions");
    for (const Conditions choice : {Conditions::today, Conditions::thesis}) {
      if (name == to_string(choice)) return choice;
    }
    fail(line_of(node), "conditions must be \"today\" or \"thesis\", got \"" + name + "\"");
  }

  void read_scenario_files(const toml::array& files, std::optional<std::int64_t> runs,
                           std::optional<Conditions> conditions) {
    std::set<fs::path> seen;
    for (const toml::node& node : files) {
      const fs::path file = (experiment_.file.parent_path() / string_value(node, "scenarios")).lexically_normal();
      if (!fs::is_regular_file(file)) fail(line_of(node), "scenario file " + file.string() + " does not exist");
      if (!seen.insert(file).second) fail(line_of(node), "scenarios names " + file.string() + " twice");
      for (Scenario& scenario : read_scenarios(file, conditions)) {
        if (runs) scenario.runs = static_cast<int>(*runs);
        check_planner_names(scenario);
        for (const planners::PlannerDescription* planner : experiment_.planners) {
          resolve_planner_parameters(scenario, *planner);
        }
        experiment_.scenarios.push_back(std::move(scenario));
      }
    }
  }

  // After the scenarios: every scenario must have each run asked for.
  void read_replays(const toml::node& node) {
    const toml::array* runs = node.as_array();
    if (!runs) fail(line_of(node), "replays must be an array of run indices, e.g. replays = [0, 2]");
    for (const toml::node& element : *runs) {
      const auto* integer = element.as_integer();
      if (!integer || integer->get() < 0) fail(line_of(element), "replays must hold run indices (integers from 0)");
      for (const Scenario& scenario : experiment_.scenarios) {
        if (integer->get() >= scenario.runs) {
          fail(line_of(element), "replays asks for run " + std::to_string(integer->get()) + ", but scenario " +
                                     scenario.name + " has runs 0.." + std::to_string(scenario.runs - 1));
        }
      }
      const int run = static_cast<int>(integer->get());
      if (std::ranges::find(experiment_.replays, run) == experiment_.replays.end()) experiment_.replays.push_back(run);
    }
  }

  ExperimentFile experiment_;
};

}  // namespace

ExperimentFile read_experiment_file(const fs::path& file) { return ExperimentFileReader(file).read(); }

}  // namespace replan::experiments
