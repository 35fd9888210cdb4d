#include "experiments/report/ompl_export.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/experiment_runs_file.h"
#include "geometry/base/parse_decimal.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

// planning_time is a real that an unsolved run carries as the time limit, as OMPL's
// benchmark logs the time its planner was given when it found nothing.
enum class Kind { real, planning_time, integer, boolean, run_status };

struct Column {
  std::string ompl_name;  // as OMPL's log declares it; spaces become underscores in the database
  std::string runs_column;
  Kind kind;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> list{
      // OMPL's time is the planner's, its memory MB of 2^20 bytes (as its benchmark divides).
      {"time", "planning_cpu_seconds", Kind::planning_time},
      {"memory", "peak_rss_mib", Kind::real},
      {"solved", "success", Kind::boolean},
      {"solved without contact", "success_without_contact", Kind::boolean},
      {"collision checks", "collision_checks", Kind::integer},
      {"nearest neighbor lookups", "lookups", Kind::integer},
      {"solution length", "path_length", Kind::real},
      {"time to goal", "time_to_goal", Kind::real},
      {"stalled time", "stalled_seconds", Kind::real},
      {"first contact time", "first_contact_time", Kind::real},
      {"min clearance", "min_clearance", Kind::real},
      {"run", "run", Kind::integer},
      {"restarts", "restarts", Kind::integer},
      {"contacts", "contacts", Kind::integer},
      {"ticks", "ticks", Kind::integer},
      {"run status", "status", Kind::run_status},
  };
  return list;
}

constexpr std::string_view type_name(Kind kind) {
  switch (kind) {
    case Kind::real:
    case Kind::planning_time:
      return "REAL";
    case Kind::integer:
      return "INTEGER";
    case Kind::boolean:
      return "BOOLEAN";
    case Kind::run_status:
      return "ENUM";
  }
  return "";
}

// The enum's values in order; OMPL stores a run's as its index.
const std::vector<std::string_view>& run_statuses() {
  static const std::vector<std::string_view> statuses{"ok", "error", "crashed", "timeout"};
  return statuses;
}

// run_statuses() lists the statuses in RunStatus's order.
std::string status_index(RunStatus status) { return std::to_string(static_cast<int>(status)); }

// `row` is row_of(result): the values as runs.csv writes them, empty where unmeasured.
// `time_limit` is the log's seconds per run, empty when unknown.
std::string ompl_value(const RunResult& result, const RunRow& row, const Column& column,
                       const std::string& time_limit) {
  if (column.kind == Kind::run_status) return status_index(result.status);
  if (column.kind == Kind::planning_time && !(result.ok() && result.record.success)) return time_limit;
  const std::string& value = row.value(column.runs_column);
  // A run that failed reached no goal, whatever else it left unmeasured.
  if (column.kind != Kind::boolean) return value;
  if (!result.ok()) return "0";
  return value == "true" ? "1" : "0";
}

// TOML text as a log's value: strings lose their quotes.
std::string plain(const std::string& toml_text) {
  if (toml_text.size() >= 2 && toml_text.front() == '"' && toml_text.back() == '"') {
    return toml_text.substr(1, toml_text.size() - 2);
  }
  return toml_text;
}

bool is_number(const std::string& text) { return parse_finite_decimal(text).value.has_value(); }

// Experiment properties become columns of OMPL's experiments table: SQL names.
std::string column_name(const std::string& key) {
  std::string name = "scenario_" + key;
  std::replace_if(
      name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

struct ScenarioRuns {
  std::map<std::string, std::vector<const RunResult*>> by_planner;
};

void write_log(std::ostream& out, const std::string& scenario, const ScenarioRuns& runs,
               const std::optional<Manifest>& manifest) {
  const ScenarioSettings* settings = nullptr;
  const ManifestInvocation* first = nullptr;
  const ManifestInvocation* last = nullptr;
  if (manifest) {
    if (const auto found = manifest->scenarios.find(scenario); found != manifest->scenarios.end()) {
      settings = &found->second;
    }
    if (!manifest->invocations.empty()) {
      first = &manifest->invocations.front();
      last = &manifest->invocations.back();
    }
  }
  const auto setting = [settings](const std::string& key) -> std::string {
    if (!settings) return "";
    const auto found = settings->keys.find(key);
    return found == settings->keys.end() ? "" : plain(found->second);
  };
  const std::string machine = last ? last->machine : "";
  const std::size_t host_start = machine.find(' ');
  const std::string host = host_start == std::string::npos
                               ? "unknown"
                               : machine.substr(host_start + 1, machine.find(' ', host_start + 1) - host_start - 1);

  out << "replan version " << (last && !last->version.empty() ? last->version : "unknown") << '\n';
  out << "Experiment " << scenario << '\n';
  out << (settings ? settings->keys.size() : 0) << " experiment properties\n";
  if (settings) {
    for (const auto& [key, value] : settings->keys) {
      const std::string text = plain(value);
      out << column_name(key) << ' ' << (is_number(text) ? "REAL" : "TEXT") << " = " << text << '\n';
    }
  }
  out << "Running on " << host << '\n';
  out << "Starting at " << (first ? first->started : "unknown") << '\n';
  out << "<<<|\n";
  if (settings) {
    for (const auto& [key, value] : settings->keys) out << key << " = " << value << '\n';
  } else {
    out << "(the folder has no manifest.toml)\n";
  }
  out << "|>>>\n<<<|\n" << (machine.empty() ? "unknown" : machine) << "\n|>>>\n";
  const std::string seed = setting("seed");
  out << (seed.empty() ? "0" : seed) << " is the random seed\n";
  // The scenario's cutoff is the time limit; 0 (none, to OMPL) without a manifest.
  const std::string time_limit = setting("cutoff_seconds");
  out << (time_limit.empty() ? "0" : time_limit) << " seconds per run\n";
  out << (last ? last->run_memory_mib : 0) << " MB per run\n";
  std::size_t most_runs = 0;
  double cpu_seconds = 0;
  for (const auto& [planner, rows] : runs.by_planner) {
    most_runs = std::max(most_runs, rows.size());
    for (const RunResult* result : rows) {
      if (result->ok()) cpu_seconds += result->record.planning_cpu_seconds;
    }
  }
  out << most_runs << " runs per planner\n";
  out << cpu_seconds << " seconds spent to collect the data\n";
  out << "1 enum types\nrun_status";
  for (const std::string_view status : run_statuses()) out << '|' << status;
  out << '\n';
  out << runs.by_planner.size() << " planners\n";
  for (const auto& [planner, rows] : runs.by_planner) {
    out << planner << '\n';
    const std::map<std::string, std::string>* parameters = nullptr;
    if (settings) {
      if (const auto found = settings->planners.find(planner); found != settings->planners.end()) {
        parameters = &found->second;
      }
    }
    out << (parameters ? parameters->size() : 0) << " common properties\n";
    if (parameters) {
      for (const auto& [name, value] : *parameters) out << name << " = " << plain(value) << '\n';
    }
    out << columns().size() << " properties for each run\n";
    for (const Column& column : columns()) out << column.ompl_name << ' ' << type_name(column.kind) << '\n';
    out << rows.size() << " runs\n";
    for (const RunResult* result : rows) {
      const RunRow row = row_of(*result);
      for (const Column& column : columns()) out << ompl_value(*result, row, column, time_limit) << "; ";
      out << '\n';
    }
    out << ".\n";
  }
}

}  // namespace

std::vector<fs::path> export_ompl_logs(const fs::path& folder, const fs::path& out) {
  const std::vector<RunResult> results = read_run_results(folder / "runs.csv");
  const std::optional<Manifest> manifest = read_manifest(folder);
  std::map<std::string, ScenarioRuns> scenarios;
  for (const RunResult& result : results) {
    scenarios[result.record.scenario].by_planner[result.record.planner].push_back(&result);
  }
  const fs::path target = out.empty() ? folder / "ompl" : out;
  fs::create_directories(target);
  std::vector<fs::path> written;
  for (const auto& [scenario, runs] : scenarios) {
    const fs::path file = target / (scenario + ".log");
    std::ofstream log(file);
    if (!log) throw std::runtime_error(file.string() + ": cannot be written");
    write_log(log, scenario, runs, manifest);
    if (!log) throw std::runtime_error(file.string() + ": writing failed");
    written.push_back(file);
  }
  return written;
}

}  // namespace replan::experiments
