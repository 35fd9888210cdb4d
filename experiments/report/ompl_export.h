// `replan export-ompl DIR`: an experiment's runs (DIR/runs.csv, with DIR/manifest.toml
// when present) in OMPL's benchmark log format, one log a scenario, so that OMPL's
// ompl_benchmark_statistics builds its SQLite database from them and Planner Arena plots
// them. Each scenario is an OMPL experiment, each planner an OMPL planner with its
// parameters as common properties, each run a row:
//
//   time REAL                     planning CPU seconds; an unsolved run's is the time limit
//                                 (the log's seconds per run: the scenario's cutoff)
//   memory REAL                   peak resident memory of the run's process, MiB (OMPL's MB)
//   solved BOOLEAN                the goal was reached (the thesis's S.R.)
//   solved_without_contact BOOLEAN
//   collision_checks INTEGER, nearest_neighbor_lookups INTEGER   (the thesis's C.C., N.N.)
//   solution_length REAL          the path driven, map units
//   time_to_goal REAL             simulated seconds to the goal (empty: not reached)
//   stalled_time REAL, first_contact_time REAL, min_clearance REAL
//   run INTEGER, restarts INTEGER, contacts INTEGER, ticks INTEGER
//   run_status ENUM               ok, error, crashed or timeout (runs.csv's status)
//
// The log's MB per run is the experiment's memory limit (0: none). Unmeasured values are
// empty (NULL in the database), never 0.
#pragma once

#include <filesystem>
#include <vector>

namespace replan::experiments {

// Writes OUT/<scenario>.log for every scenario in DIR/runs.csv (OUT is DIR/ompl when not
// given) and returns the files written. Throws std::runtime_error naming the file and line
// of a bad runs.csv or manifest.
std::vector<std::filesystem::path> export_ompl_logs(const std::filesystem::path& folder,
                                                    const std::filesystem::path& out = {});

}  // namespace replan::experiments
