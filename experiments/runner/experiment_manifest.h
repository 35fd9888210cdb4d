// manifest.toml, the description an output folder keeps of itself: the experiment files
// as run, every setting of every scenario (defaults included) and of every planner in it
// (with the file and content hash of a plugin's planner), and each invocation that wrote
// the folder (program version, compiler, machine, start and end time). A resumed experiment or a merge checks that the
// runs it adds were made with the same settings as those already there.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experiments/scenario/scenario.h"
#include "planners/catalogue/planner_catalogue.h"

namespace replan::experiments {

struct ManifestExperiment {
  std::string file;
  std::string contents;
  friend bool operator==(const ManifestExperiment&, const ManifestExperiment&) = default;
};

// Values as TOML text (30, 0.05, "dynamic"), so that settings compare exactly.
struct ScenarioSettings {
  std::map<std::string, std::string> keys;  // every scenario key that is set, by dotted name
  // Each planner run in the scenario, with every parameter it ran with.
  std::map<std::string, std::map<std::string, std::string>> planners;
  // The plugin each plugin planner came from: its file, and the content hash that tells
  // a rebuilt one (plugin_loader.h).
  struct Plugin {
    std::string file;
    std::string hash;
  };
  std::map<std::string, Plugin> plugins;
  // The file behind each content.* key, to name it when it changed (not written: the
  // scenario keys hold the map's and positions' paths).
  std::map<std::string, std::string> content_files;
};

struct ManifestInvocation {
  std::string command;   // "experiment" or "merge"
  std::string started;   // UTC, ISO 8601
  std::string finished;  // empty while it runs, and after a kill
  std::string version;   // `git describe` when the program was configured
  std::string compiler;
  std::string machine;
  std::size_t jobs = 0;              // experiment
  std::string shard;                 // experiment: "K/N", empty when unsharded
  std::vector<std::string> sources;  // merge: the folders merged
  std::size_t runs_planned = 0;      // experiment: the runs of its share
  std::size_t runs_skipped = 0;      // experiment: already in runs.csv
  std::size_t runs_done = 0;         // rows it wrote
  std::size_t failures = 0;          // rows with an error status
  // experiment: the guards its runs ran under (RunGuards; 0: no limit)
  double run_timeout_seconds = 0;
  std::size_t run_memory_mib = 0;
};

struct Manifest {
  std::vector<ManifestExperiment> experiments;
  std::map<std::string, ScenarioSettings> scenarios;
  std::vector<ManifestInvocation> invocations;

  void add_experiment(const ManifestExperiment& experiment);  // once
  // Throws std::runtime_error if a scenario of that name is recorded with other settings,
  // or a planner in it with other parameters or from another plugin build; new planners
  // join it.
  void add_scenario(const std::string& name, const ScenarioSettings& settings);
  // Another folder's experiments, scenarios and invocations.
  void add(const Manifest& other);
};

// A resume continues the experiments a folder was written by. Throws std::runtime_error,
// naming the file, for an experiment in `now` that `recorded` does not hold: one whose file
// changed since, or another experiment. An experiment file that moved is the same one.
void check_same_experiments(const Manifest& recorded, const std::vector<ManifestExperiment>& now,
                            const std::filesystem::path& folder);

ScenarioSettings scenario_settings(const Scenario& scenario,
                                   const std::vector<const planners::PlannerDescription*>& planners);

// An invocation of this program starting now, with its version, compiler and machine.
ManifestInvocation start_invocation(std::string command);
std::string utc_now();
// `git describe --always --dirty` of the source when the program was last built.
std::string program_version();

// nullopt if the folder holds no manifest.toml; throws std::runtime_error for one that
// does not read.
std::optional<Manifest> read_manifest(const std::filesystem::path& folder);
// Replaces the folder's manifest.toml in one rename, so it is never seen half-written.
void write_manifest(const Manifest& manifest, const std::filesystem::path& folder);

}  // namespace replan::experiments
