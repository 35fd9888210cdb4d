// Runs planned runs, each in a child process of its own (`child_process.h`), at most
// `jobs` at a time, appending each one's row to runs.csv as it finishes. A run that
// crashes, runs too long or runs out of memory is a row with a failure status, and the
// other runs go on. Each run builds its own world and planner from (scenario, planner,
// run index), so its row does not depend on the number of jobs or on which runs finish
// first.
#pragma once

#include <cstddef>
#include <vector>

#include "experiments/runner/experiment_plan.h"
#include "experiments/runner/experiment_progress.h"
#include "experiments/runner/experiment_runs_file.h"

namespace replan::experiments {

// Limits on each run, which are the runner's, not the experiment's: a run that meets one
// is a failure, not a result.
struct RunGuards {
  // Wall-clock seconds, far above what a run takes (the bundled experiments' runs take
  // under two seconds); past them the run's process is killed and its status is
  // "timeout: ...". 0: no limit.
  double timeout_seconds = 600;
  // Address space in MiB, far above what a run needs (about 10 MiB resident) yet within
  // what a machine has: an allocation beyond it fails, and the run is "error: out of
  // memory". 0: no limit. Not applied under AddressSanitizer (address_space_limit_supported()).
  std::size_t memory_mib = 4096;
};

struct RunnerCounts {
  std::size_t done = 0;
  std::size_t failures = 0;  // rows with a failure status
};

// One run's row: its record, or the error it threw ("out of memory" for std::bad_alloc).
RunRow run_row(const PlannedRun& planned);

// Runs them, at most `jobs` (at least one) at a time, each in a child process. A child
// that dies by a signal or exits without its row is a "crashed: ..." row; one over the
// time limit is killed and is a "timeout: ..." row. A row that cannot be written kills
// the children still running and is rethrown. Runs of one index in cells of one identity (cell_identity.h) are
// run once, and a row that is ok is written under each of their names. The children share
// the maps and positions the parent read (SharedWorldFiles). Call from a single-threaded process.
RunnerCounts run_all(const std::vector<PlannedRun>& runs, std::size_t jobs, const RunGuards& guards,
                     RunsFileWriter& out, ProgressLine& progress);

}  // namespace replan::experiments
