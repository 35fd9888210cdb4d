// runs.csv, the results of an experiment: one row per run, the columns of a RunRecord and
// a `status`: "ok", or a failure: "error: " and what the run threw, "crashed: " and how
// its process died, "timeout: " and the limit it ran over. Rows are appended as runs finish,
// one write each, so a killed experiment leaves complete rows and at most one partial
// last line, which reopening drops. Rows are keyed by (scenario, planner, run).
#pragma once

#include <compare>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/sim/run_record.h"
#include "experiments/sim/run_record_row.h"

namespace replan::experiments {

struct RunKey {
  std::string scenario;
  std::string planner;
  int run = 0;
  friend auto operator<=>(const RunKey&, const RunKey&) = default;
};

// Every column of runs.csv, in order: run_record_columns() with "status" before the
// primitive work's columns (appended last when they were added).
const std::vector<std::string>& runs_file_columns();
// The index of a column of runs.csv; throws std::invalid_argument for an unknown name.
std::size_t runs_file_column(std::string_view name);

inline constexpr std::string_view status_ok = "ok";
inline constexpr std::string_view status_error_prefix = "error: ";
inline constexpr std::string_view status_crashed_prefix = "crashed: ";
inline constexpr std::string_view status_timeout_prefix = "timeout: ";

struct RunRow {
  std::vector<std::string> values;  // one per column of runs_file_columns()

  RunKey key() const;
  const std::string& value(std::string_view column) const { return values[runs_file_column(column)]; }
  bool ok() const { return value("status") == status_ok; }
};

// How a run ended, as its row's status says.
enum class RunStatus { ok, error, crashed, timeout };

// A row of runs.csv read back: the record (of a failed run only its key and seed) and how
// the run ended, with a failure's detail (what follows "crashed: ", say).
struct RunResult {
  RunRecord record;
  RunStatus status = RunStatus::ok;
  std::string status_detail;  // empty for ok

  RunKey key() const { return {record.scenario, record.planner, record.run}; }
  bool ok() const { return status == RunStatus::ok; }
  friend bool operator==(const RunResult&, const RunResult&) = default;
};

// The status column's text: "ok", or a failure's prefix followed by its detail.
std::string status_text(RunStatus status, std::string_view detail);

// One row of runs.csv, its columns found by name. A failed run's measurements must be
// empty. Throws FileError naming the row's file, line and the column at fault.
RunResult parse_run_result(const RowText& row);

// The row that reads back as `result`: the inverse of parse_run_result.
RunRow row_of(const RunResult& result);

RunRow ok_row(const RunRecord& record);
// A run that failed: its key and seed, `status` (a failure prefix and what happened),
// every measurement empty.
RunRow failed_row(const RunKey& key, std::uint64_t seed, std::string status);
// A run that threw: a failed row with the message after status_error_prefix.
RunRow error_row(const RunKey& key, std::uint64_t seed, std::string_view message);

// Reads runs.csv strictly: the header must be runs_file_columns(), every row complete
// and well formed (parse_run_result), no key twice. Throws std::runtime_error naming the
// file and line (and the column, for a bad value).
std::vector<RunResult> read_run_results(const std::filesystem::path& file);
// The same rows as text, each as row_of() writes it (to compare and write back rows).
std::vector<RunRow> read_runs_file(const std::filesystem::path& file);

// Writes a whole runs.csv (header and rows), replacing the file.
void write_runs_file(const std::filesystem::path& file, const std::vector<RunRow>& rows);

// runs.csv open for appending by one experiment at a time (an exclusive lock; a second
// writer is refused). Reopening keeps its rows, dropping a trailing partial line;
// append() is safe to call from several threads.
class RunsFileWriter {
 public:
  enum class Existing { keep, discard };
  RunsFileWriter(const std::filesystem::path& file, Existing existing);
  ~RunsFileWriter();
  RunsFileWriter(const RunsFileWriter&) = delete;
  RunsFileWriter& operator=(const RunsFileWriter&) = delete;

  // The keys of the rows already in the file when it was opened.
  const std::set<RunKey>& recorded() const { return recorded_; }
  // Writes the row in one write, handed to the operating system before it returns.
  void append(const RunRow& row);

 private:
  void write_all(std::string_view text);

  std::filesystem::path file_;
  int descriptor_ = -1;
  std::set<RunKey> recorded_;
  std::mutex mutex_;
};

}  // namespace replan::experiments
