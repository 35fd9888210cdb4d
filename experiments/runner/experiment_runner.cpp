#include "experiments/runner/experiment_runner.h"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <system_error>
#include <utility>

#include "experiments/runner/cell_identity.h"
#include "experiments/runner/child_process.h"
#include "experiments/sim/simulation.h"
#include "experiments/sim/true_world_setup.h"
#include "geometry/base/csv.h"
#include "geometry/base/number_text.h"

namespace replan::experiments {
namespace {

using Clock = std::chrono::steady_clock;
// Times in double seconds cannot overflow, whatever the time limit.
using Seconds = std::chrono::duration<double>;

// How often the progress line is refreshed while no run finishes.
constexpr std::chrono::milliseconds progress_interval(100);

struct ActiveRun {
  const PlannedRun* planned;
  std::unique_ptr<ChildProcess> child;
  Clock::time_point started;
};

// Before the run meets its time limit; infinite without one.
Seconds time_left(const ActiveRun& run, const RunGuards& guards) {
  if (guards.timeout_seconds <= 0) return Seconds(std::numeric_limits<double>::infinity());
  return Seconds(guards.timeout_seconds) - (Clock::now() - run.started);
}

// The row a child wrote: one complete CSV line with the columns of runs.csv and the
// run's key, or nullopt.
std::optional<RunRow> written_row(const std::string& text, const PlannedRun& planned) {
  if (!text.ends_with('\n')) return std::nullopt;
  std::optional<std::vector<std::string>> fields = split_csv_line(std::string_view(text).substr(0, text.size() - 1));
  if (!fields || fields->size() != runs_file_columns().size()) return std::nullopt;
  RunRow row{std::move(*fields)};
  if (row.key() != planned.key()) return std::nullopt;
  return row;
}

RunRow ended_row(ActiveRun& active) {
  const ChildEnd end = active.child->wait();
  if (std::optional<RunRow> row = written_row(active.child->output(), *active.planned)) {
    // A failed run's measurements stay empty, its memory too.
    if (row->ok()) row->values[runs_file_column("peak_rss_mib")] = number_text(end.peak_rss_kib / 1024.0);
    return std::move(*row);
  }
  std::string status = std::string(status_crashed_prefix) + end.describe();
  if (!end.by_signal) status += " without writing its row";
  return failed_row(active.planned->key(), active.planned->scenario->seed, std::move(status));
}

RunRow timed_out_row(ActiveRun& active, double timeout_seconds) {
  active.child->kill();
  return failed_row(
      active.planned->key(), active.planned->scenario->seed,
      std::string(status_timeout_prefix) + "killed after " + number_text(timeout_seconds) + " s of wall-clock time");
}

// Waits until a child writes or ends, a run meets its time limit, or it is time to
// refresh the progress line.
void wait_for_children(const std::vector<ActiveRun>& active, const RunGuards& guards) {
  std::vector<pollfd> descriptors;
  Seconds wait = progress_interval;
  for (const ActiveRun& run : active) {
    descriptors.push_back({run.child->output_descriptor(), POLLIN, 0});
    wait = std::min(wait, time_left(run, guards));
  }
  const int milliseconds = static_cast<int>(std::ceil(std::max(wait.count(), 0.0) * 1000));
  if (::poll(descriptors.data(), descriptors.size(), milliseconds) < 0 && errno != EINTR) {
    throw std::system_error(errno, std::generic_category(), "cannot wait for the runs' processes");
  }
}

}  // namespace

RunRow run_row(const PlannedRun& planned) {
  try {
    return ok_row(simulate_run(*planned.scenario, *planned.planner, planned.run));
  } catch (const std::bad_alloc&) {
    return error_row(planned.key(), planned.scenario->seed, "out of memory");
  } catch (const std::exception& error) {
    return error_row(planned.key(), planned.scenario->seed, error.what());
  } catch (...) {
    return error_row(planned.key(), planned.scenario->seed, "an exception of unknown type");
  }
}

RunnerCounts run_all(const std::vector<PlannedRun>& runs, std::size_t jobs, const RunGuards& guards,
                     RunsFileWriter& out, ProgressLine& progress) {
  const std::size_t slots = std::max<std::size_t>(jobs, 1);
  std::optional<std::size_t> address_space_bytes;
  if (guards.memory_mib > 0) address_space_bytes = guards.memory_mib << 20;

  // Identical runs are run once: the others wait for its row and take it under their own
  // scenario's name. A failed row is not taken, as its message may name the scenario's
  // file: those runs are run themselves.
  std::vector<std::size_t> queue;                              // indices into runs, in their order
  std::vector<std::vector<std::size_t>> waiting(runs.size());  // by the run that is run
  std::map<std::pair<const Scenario*, const planners::PlannerDescription*>, std::string> identities;
  std::map<std::pair<std::string, int>, std::size_t> run_of_identity;
  std::vector<const Scenario*> scenarios;
  for (std::size_t index = 0; index < runs.size(); ++index) {
    const PlannedRun& planned = runs[index];
    auto cell = identities.find({planned.scenario, planned.planner});
    if (cell == identities.end()) {
      cell =
          identities
              .emplace(std::pair(planned.scenario, planned.planner), cell_identity(*planned.scenario, *planned.planner))
              .first;
    }
    const auto [first, added] = run_of_identity.emplace(std::pair(cell->second, planned.run), index);
    if (!added) {
      waiting[first->second].push_back(index);
      continue;
    }
    queue.push_back(index);
    if (std::ranges::find(scenarios, planned.scenario) == scenarios.end()) scenarios.push_back(planned.scenario);
  }
  // The children share the files the parent read (copy-on-write) instead of each reading them again.
  const SharedWorldFiles shared_files(scenarios);

  RunnerCounts counts;
  const auto record = [&](const RunRow& row) {
    out.append(row);
    ++counts.done;
    if (!row.ok()) ++counts.failures;
  };
  // Destroying a child kills it: a row that cannot be written leaves no run behind.
  std::vector<ActiveRun> active;
  for (std::size_t next = 0; next < queue.size() || !active.empty();) {
    for (; active.size() < slots && next < queue.size(); ++next) {
      const PlannedRun& planned = runs[queue[next]];
      const auto work = [&planned] { return csv_line(run_row(planned).values); };
      active.push_back({&planned, std::make_unique<ChildProcess>(work, address_space_bytes), Clock::now()});
    }
    wait_for_children(active, guards);
    for (auto run = active.begin(); run != active.end();) {
      std::optional<RunRow> row;
      if (!run->child->read_output()) {
        row = ended_row(*run);
      } else if (time_left(*run, guards) <= Seconds(0)) {
        row = timed_out_row(*run, guards.timeout_seconds);
      }
      if (!row) {
        ++run;
        continue;
      }
      record(*row);
      for (const std::size_t same : waiting[static_cast<std::size_t>(run->planned - runs.data())]) {
        if (!row->ok()) {
          queue.push_back(same);
          continue;
        }
        RunRow copy = *row;
        copy.values[runs_file_column("scenario")] = runs[same].scenario->name;
        record(copy);
      }
      run = active.erase(run);
    }
    progress.update(counts.done, counts.failures);
  }
  progress.finish(counts.done, counts.failures);
  return counts;
}

}  // namespace replan::experiments
