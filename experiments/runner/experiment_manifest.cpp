#include "experiments/runner/experiment_manifest.h"

#include <sys/utsname.h>
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "experiments/program_version.h"
#include "experiments/runner/input_fingerprint.h"
#include "experiments/scenario/planner_parameters.h"
#include "experiments/scenario/scenario_keys.h"
#include "experiments/scenario/toml_value.h"
#include "geometry/base/number_text.h"
#include "planners/catalogue/plugin_loader.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view manifest_name = "manifest.toml";
constexpr std::string_view planners_key = "planners";
constexpr std::string_view plugins_key = "plugins";

// The text fields that say who ran an invocation, in the order the manifest writes them.
constexpr std::array<std::pair<std::string_view, std::string ManifestInvocation::*>, 6> identity_fields{{
    {"command", &ManifestInvocation::command},
    {"started", &ManifestInvocation::started},
    {"finished", &ManifestInvocation::finished},
    {"version", &ManifestInvocation::version},
    {"compiler", &ManifestInvocation::compiler},
    {"machine", &ManifestInvocation::machine},
}};

std::string toml_string(std::string_view text) { return to_toml(ScenarioValue(std::string(text))); }

// A key as TOML writes it: bare when it can be, quoted otherwise.
std::string toml_key(std::string_view key) {
  const bool bare = !key.empty() && std::ranges::all_of(key, [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  return bare ? std::string(key) : toml_string(key);
}

// Experiment files are shown as they are, in a multi-line literal string, when TOML
// allows it.
std::string toml_text_block(const std::string& text) {
  const bool literal =
      text.find("'''") == std::string::npos && !text.ends_with('\'') && std::ranges::none_of(text, [](char c) {
        const auto byte = static_cast<unsigned char>(c);
        return (byte < 0x20 && c != '\n' && c != '\t') || byte == 0x7f;
      });
  return literal ? "'''\n" + text + "'''" : toml_string(text);
}

std::string compiler() {
#if defined(__clang__)
  return __VERSION__;
#elif defined(__GNUC__)
  return "GCC " __VERSION__;
#else
  return __VERSION__;
#endif
}

std::string machine() {
  utsname name{};
  if (uname(&name) != 0) return "unknown";
  return std::string(name.sysname) + " " + name.nodename + " " + name.release + " " + name.version + " " + name.machine;
}

class ManifestParser {
 public:
  explicit ManifestParser(fs::path file) : file_(std::move(file)) {}

  Manifest parse() const {
    toml::table root;
    try {
      root = toml::parse_file(file_.string());
    } catch (const toml::parse_error& error) {
      fail(std::to_string(error.source().begin.line) + ": " + std::string(error.description()));
    }
    Manifest manifest;
    for (const toml::table* experiment : tables_of(root, "experiments")) {
      manifest.experiments.push_back({text(*experiment, "file"), text(*experiment, "contents")});
    }
    for (const toml::table* table : tables_of(root, "invocations")) manifest.invocations.push_back(invocation(*table));
    if (const toml::node* scenarios = root.get("scenarios")) {
      if (!scenarios->is_table()) fail("scenarios is not a table");
      for (const auto& [name, node] : *scenarios->as_table()) {
        if (!node.is_table()) fail("scenarios." + std::string(name.str()) + " is not a table");
        manifest.scenarios[std::string(name.str())] = settings(*node.as_table());
      }
    }
    return manifest;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error(file_.string() + ": " + problem + " (not a manifest this program wrote)");
  }

  std::vector<const toml::table*> tables_of(const toml::table& root, std::string_view key) const {
    std::vector<const toml::table*> tables;
    const toml::node* node = root.get(key);
    if (!node) return tables;
    if (!node->is_array_of_tables()) fail(std::string(key) + " is not an array of tables");
    for (const toml::node& element : *node->as_array()) tables.push_back(element.as_table());
    return tables;
  }

  std::string text(const toml::table& table, std::string_view key) const {
    const toml::node* node = table.get(key);
    if (!node) return {};
    if (!node->is_string()) fail(std::string(key) + " is not a string");
    return node->as_string()->get();
  }

  std::size_t count(const toml::table& table, std::string_view key) const {
    const toml::node* node = table.get(key);
    if (!node) return 0;
    if (!node->is_integer() || node->as_integer()->get() < 0) fail(std::string(key) + " is not a count");
    return static_cast<std::size_t>(node->as_integer()->get());
  }

  double seconds(const toml::table& table, std::string_view key) const {
    const toml::node* node = table.get(key);
    if (!node) return 0;
    const std::optional<double> value = node->value<double>();
    if (!value || !(*value >= 0) || !std::isfinite(*value))
      fail(std::string(key) + " is not a finite number of seconds");
    return *value;
  }

  ManifestInvocation invocation(const toml::table& table) const {
    ManifestInvocation invocation;
    for (const auto& [key, field] : identity_fields) invocation.*field = text(table, key);
    invocation.jobs = count(table, "jobs");
    invocation.shard = text(table, "shard");
    if (const toml::node* sources = table.get("sources")) {
      if (!sources->is_array()) fail("sources is not an array");
      for (const toml::node& source : *sources->as_array()) {
        if (!source.is_string()) fail("sources holds a value that is not a string");
        invocation.sources.push_back(source.as_string()->get());
      }
    }
    invocation.runs_planned = count(table, "runs_planned");
    invocation.runs_skipped = count(table, "runs_skipped");
    invocation.runs_done = count(table, "runs_done");
    invocation.failures = count(table, "failures");
    invocation.run_timeout_seconds = seconds(table, "run_timeout_seconds");
    invocation.run_memory_mib = count(table, "run_memory_mib");
    return invocation;
  }

  // Flattens tables into dotted keys, as the scenario keys are named.
  void flatten(const toml::table& table, const std::string& prefix, std::map<std::string, std::string>& out) const {
    for (const auto& [key, node] : table) {
      const std::string name = prefix + toml_key(key.str());
      if (const toml::table* child = node.as_table()) {
        flatten(*child, name + ".", out);
      } else if (const std::optional<ScenarioValue> value = single_value(node)) {
        out[name] = to_toml(*value);
      } else {
        fail("scenario setting " + name + " is not a single value");
      }
    }
  }

  ScenarioSettings settings(const toml::table& table) const {
    ScenarioSettings settings;
    for (const auto& [key, node] : table) {
      if (key == planners_key && node.is_table()) {
        for (const auto& [planner, parameters] : *node.as_table()) {
          if (!parameters.is_table()) fail("the parameters of " + std::string(planner.str()) + " are not a table");
          flatten(*parameters.as_table(), "", settings.planners[std::string(planner.str())]);
        }
      } else if (key == plugins_key && node.is_table()) {
        for (const auto& [planner, plugin] : *node.as_table()) {
          if (!plugin.is_table()) fail("the plugin of " + std::string(planner.str()) + " is not a table");
          settings.plugins[std::string(planner.str())] = {text(*plugin.as_table(), "file"),
                                                          text(*plugin.as_table(), "hash")};
        }
      } else {
        toml::table single;
        single.insert(key, node);
        flatten(single, "", settings.keys);
      }
    }
    return settings;
  }

  fs::path file_;
};

void write_invocation(const ManifestInvocation& invocation, std::ostream& out) {
  out << "\n[[invocations]]\n";
  const auto text = [&out](std::string_view key, const std::string& value) {
    if (!value.empty()) out << key << " = " << toml_string(value) << '\n';
  };
  const auto count = [&out](std::string_view key, std::size_t value) { out << key << " = " << value << '\n'; };
  for (const auto& [key, field] : identity_fields) text(key, invocation.*field);
  if (invocation.jobs > 0) count("jobs", invocation.jobs);
  text("shard", invocation.shard);
  if (!invocation.sources.empty()) {
    out << "sources = [";
    for (std::size_t i = 0; i < invocation.sources.size(); ++i) {
      out << (i > 0 ? ", " : "") << toml_string(invocation.sources[i]);
    }
    out << "]\n";
  }
  if (invocation.command != "merge") {
    count("runs_planned", invocation.runs_planned);
    count("runs_skipped", invocation.runs_skipped);
    out << "run_timeout_seconds = " << number_text(invocation.run_timeout_seconds) << '\n';
    count("run_memory_mib", invocation.run_memory_mib);
  }
  count("runs_done", invocation.runs_done);
  count("failures", invocation.failures);
}

// How many runs a scenario has says nothing of how each runs: runs 0-9 of a 10-run
// experiment are those of a 100-run one.
constexpr std::string_view runs_key = "runs";

std::string describe_difference(const std::map<std::string, std::string>& recorded,
                                const std::map<std::string, std::string>& now) {
  for (const auto& [key, value] : recorded) {
    if (key == runs_key) continue;
    const auto other = now.find(key);
    if (other == now.end()) return key + " was " + value + ", now unset";
    if (other->second != value) return key + " was " + value + ", now " + other->second;
  }
  for (const auto& [key, value] : now) {
    if (key != runs_key && !recorded.contains(key)) return key + " was unset, now " + value;
  }
  return {};
}

// A planner recorded and run again must come from the same build of the same plugin, or
// from replan itself both times.
template <typename Conflict>
void check_plugins(ScenarioSettings& recorded, const ScenarioSettings& now, const Conflict& conflict) {
  const auto origin = [](const ScenarioSettings& settings, const std::string& planner) -> std::string {
    const auto plugin = settings.plugins.find(planner);
    return plugin == settings.plugins.end() ? "built in"
                                            : "plugin " + plugin->second.file + " with hash " + plugin->second.hash;
  };
  for (const auto& run : now.planners) {
    const std::string& planner = run.first;
    if (!recorded.planners.contains(planner)) {
      if (const auto plugin = now.plugins.find(planner); plugin != now.plugins.end()) {
        recorded.plugins[planner] = plugin->second;
      }
      continue;
    }
    const auto before = recorded.plugins.find(planner);
    const auto after = now.plugins.find(planner);
    const bool same = (before == recorded.plugins.end()) == (after == now.plugins.end()) &&
                      (after == now.plugins.end() || before->second.hash == after->second.hash);
    if (!same) {
      throw conflict("planner " + planner + " was " + origin(recorded, planner) + ", now " + origin(now, planner));
    }
  }
}

// The larger of two counts of runs written as TOML integers.
std::string more_runs(const std::string& a, const std::string& b) { return std::stoll(a) >= std::stoll(b) ? a : b; }

}  // namespace

void Manifest::add_experiment(const ManifestExperiment& experiment) {
  if (std::ranges::find(experiments, experiment) == experiments.end()) experiments.push_back(experiment);
}

void Manifest::add_scenario(const std::string& name, const ScenarioSettings& settings) {
  const auto recorded = scenarios.find(name);
  if (recorded == scenarios.end()) {
    scenarios[name] = settings;
    return;
  }
  const auto conflict = [&name](const std::string& difference) {
    return std::runtime_error("the runs of scenario '" + name + "' here were made with other settings (" + difference +
                              "); write to another folder");
  };
  // A changed setting says more than the changed bytes of the file that holds it.
  const auto settings_only = [](std::map<std::string, std::string> keys) {
    std::erase_if(keys, [](const auto& key) { return key.first.starts_with("content."); });
    return keys;
  };
  std::string difference = describe_difference(settings_only(recorded->second.keys), settings_only(settings.keys));
  if (!difference.empty()) throw conflict(difference);
  difference = describe_difference(recorded->second.keys, settings.keys);
  if (!difference.empty()) {
    const auto file = settings.content_files.find(difference.substr(0, difference.find(' ')));
    throw conflict(file == settings.content_files.end() ? difference : file->second + " changed: " + difference);
  }
  if (const auto runs = settings.keys.find(std::string(runs_key)); runs != settings.keys.end()) {
    std::string& recorded_runs = recorded->second.keys[runs->first];
    recorded_runs = recorded_runs.empty() ? runs->second : more_runs(recorded_runs, runs->second);
  }
  check_plugins(recorded->second, settings, conflict);
  for (const auto& [planner, parameters] : settings.planners) {
    const auto known = recorded->second.planners.find(planner);
    if (known == recorded->second.planners.end()) {
      recorded->second.planners[planner] = parameters;
    } else if (const std::string difference = describe_difference(known->second, parameters); !difference.empty()) {
      throw conflict("planner " + planner + ": " + difference);
    }
  }
}

void Manifest::add(const Manifest& other) {
  for (const ManifestExperiment& experiment : other.experiments) add_experiment(experiment);
  for (const auto& [name, settings] : other.scenarios) add_scenario(name, settings);
  invocations.insert(invocations.end(), other.invocations.begin(), other.invocations.end());
}

void check_same_experiments(const Manifest& recorded, const std::vector<ManifestExperiment>& now,
                            const std::filesystem::path& folder) {
  const auto remedy = "; write to another folder, or pass --extend to add its runs to those there";
  for (const ManifestExperiment& experiment : now) {
    const auto same_contents = [&experiment](const ManifestExperiment& known) {
      return known.contents == experiment.contents;
    };
    if (std::ranges::any_of(recorded.experiments, same_contents)) continue;
    const auto same_file = [&experiment](const ManifestExperiment& known) { return known.file == experiment.file; };
    if (std::ranges::any_of(recorded.experiments, same_file)) {
      throw std::runtime_error("experiment file " + experiment.file + " changed since its runs were written to " +
                               folder.string() + remedy);
    }
    std::string held;
    for (const ManifestExperiment& known : recorded.experiments) held += (held.empty() ? "" : ", ") + known.file;
    throw std::runtime_error(folder.string() + " holds the runs of " + held + "; " + experiment.file +
                             " is another experiment" + remedy);
  }
}

ScenarioSettings scenario_settings(const Scenario& scenario,
                                   const std::vector<const planners::PlannerDescription*>& planners) {
  ScenarioSettings settings;
  for (const ScenarioKey& key : scenario_keys()) {
    if (const std::optional<std::string> text = key.value_text(scenario)) settings.keys[std::string(key.name)] = *text;
  }
  // The files' contents beside their names: an edited map or scenario file is another scenario.
  const auto fingerprint = [&settings](const std::string& key, const std::filesystem::path& file) {
    settings.keys[key] = to_toml(ScenarioValue(input_fingerprint(file)));
    settings.content_files[key] = file.string();
  };
  if (!scenario.source.empty()) fingerprint("content.scenario", scenario.source);
  if (!scenario.map.empty()) fingerprint("content.map", scenario.map);
  if (scenario.moving.positions) fingerprint("content.moving.positions", *scenario.moving.positions);
  for (const planners::PlannerDescription* planner : planners) {
    auto& parameters = settings.planners[planner->name];
    for (const auto& [name, value] : resolve_planner_parameters(scenario, *planner)) {
      parameters[toml_key(name)] = to_toml(ScenarioValue(value));
    }
    if (const planners::LoadedPlugin* plugin = planners::plugin_of(planner->name)) {
      settings.plugins[planner->name] = {plugin->file.string(), plugin->content_hash};
    }
  }
  return settings;
}

std::string program_version() { return REPLAN_PROGRAM_VERSION; }

ManifestInvocation start_invocation(std::string command) {
  ManifestInvocation invocation;
  invocation.command = std::move(command);
  invocation.started = utc_now();
  invocation.version = program_version();
  invocation.compiler = compiler();
  invocation.machine = machine();
  return invocation;
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::optional<Manifest> read_manifest(const fs::path& folder) {
  const fs::path file = folder / manifest_name;
  if (!fs::exists(file)) return std::nullopt;
  return ManifestParser(file).parse();
}

void write_manifest(const Manifest& manifest, const fs::path& folder) {
  std::ostringstream out;
  out << "# What runs.csv in this folder holds and how it was made, written by replan experiment and\n"
         "# replan merge: the experiment files as run, each invocation, and every setting of each\n"
         "# scenario (defaults included) and of each planner run in it.\n";
  for (const ManifestExperiment& experiment : manifest.experiments) {
    out << "\n[[experiments]]\nfile = " << toml_string(experiment.file)
        << "\ncontents = " << toml_text_block(experiment.contents) << '\n';
  }
  for (const ManifestInvocation& invocation : manifest.invocations) write_invocation(invocation, out);
  for (const auto& [name, settings] : manifest.scenarios) {
    const std::string table = "scenarios." + toml_key(name);
    out << "\n[" << table << "]\n";
    for (const auto& [key, value] : settings.keys) out << key << " = " << value << '\n';
    for (const auto& [planner, parameters] : settings.planners) {
      out << "\n[" << table << '.' << planners_key << '.' << toml_key(planner) << "]\n";
      for (const auto& [parameter, value] : parameters) out << parameter << " = " << value << '\n';
    }
    for (const auto& [planner, plugin] : settings.plugins) {
      out << "\n[" << table << '.' << plugins_key << '.' << toml_key(planner)
          << "]\nfile = " << toml_string(plugin.file) << "\nhash = " << toml_string(plugin.hash) << '\n';
    }
  }
  const fs::path file = folder / manifest_name;
  fs::path partial = file;
  partial += ".partial";
  {
    std::ofstream written(partial, std::ios::binary | std::ios::trunc);
    written << out.str();
    if (!written.flush()) throw std::runtime_error(partial.string() + ": cannot be written");
  }
  fs::rename(partial, file);
}

}  // namespace replan::experiments
