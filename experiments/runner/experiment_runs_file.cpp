#include "experiments/runner/experiment_runs_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

#include "geometry/base/csv.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

// The runs of an experiment killed a moment ago die with it, but each holds the lock
// until the kernel has closed its descriptors: a rerun waits that long before it calls
// the file taken.
bool lock_within(int descriptor, std::chrono::milliseconds patience) {
  const auto deadline = std::chrono::steady_clock::now() + patience;
  while (::flock(descriptor, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK || std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// run_record_columns() begins with the key and the seed.
constexpr std::size_t scenario_column = 0;
constexpr std::size_t planner_column = 1;
constexpr std::size_t run_column = 2;
constexpr std::size_t seed_column = 3;

[[noreturn]] void fail(const fs::path& file, std::size_t line, const std::string& problem) {
  throw std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + problem);
}

std::string system_problem(const std::string& what) { return what + ": " + std::strerror(errno); }

std::optional<int> parse_run(const std::string& text) {
  int run = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), run);
  if (error != std::errc() || end != text.data() + text.size() || run < 0) return std::nullopt;
  return run;
}

// The failures' prefixes, each with the status it tells.
struct FailurePrefix {
  std::string_view prefix;
  RunStatus status;
};
constexpr FailurePrefix failure_prefixes[] = {{status_error_prefix, RunStatus::error},
                                              {status_crashed_prefix, RunStatus::crashed},
                                              {status_timeout_prefix, RunStatus::timeout}};

// The columns of a runs.csv written before replan counted the primitive work, and of one
// written before it measured each run's memory too.
const std::vector<std::string>& columns_without_primitive_work() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> names = runs_file_columns();
    for (const std::string& name : primitive_work_columns()) std::erase(names, name);
    return names;
  }();
  return columns;
}

const std::vector<std::string>& columns_without_memory() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> names = columns_without_primitive_work();
    std::erase(names, "peak_rss_mib");
    return names;
  }();
  return columns;
}

// Whether a runs.csv of an older replan, without peak_rss_mib or the primitive work, is
// read (those unmeasured) or refused: reports may read it, an experiment must not append
// rows of more columns to it.
enum class OlderColumns { read, refuse };

// The results of the complete lines of a runs.csv (every line ended by '\n').
std::vector<RunResult> parse_rows(std::string_view text, const fs::path& file, OlderColumns older) {
  std::vector<RunResult> results;
  std::set<RunKey> keys;
  std::size_t line_number = 0;
  bool without_memory = false;
  bool without_primitive_work = false;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++line_number;
    if (line.ends_with('\r')) line.remove_suffix(1);
    std::optional<std::vector<std::string>> fields = split_csv_line(line);
    if (!fields) fail(file, line_number, "malformed CSV (an unclosed quote or text after a closing quote)");
    if (line_number == 1) {
      without_memory = *fields == columns_without_memory();
      without_primitive_work = without_memory || *fields == columns_without_primitive_work();
      if (without_primitive_work && older == OlderColumns::refuse) {
        fail(file, 1,
             std::string("was written by an older replan, without the ") +
                 (without_memory ? "peak_rss_mib and primitive work columns" : "primitive work columns") +
                 "; write to another folder to run more");
      }
      if (*fields != runs_file_columns() && !without_primitive_work) {
        fail(file, 1, "the columns are not those of this replan's runs.csv; write to another folder");
      }
      continue;
    }
    if (without_memory && fields->size() == columns_without_memory().size()) {
      fields->insert(fields->begin() + static_cast<std::ptrdiff_t>(runs_file_column("peak_rss_mib")), "");
    }
    if (without_primitive_work && fields->size() == columns_without_primitive_work().size()) {
      fields->resize(runs_file_columns().size());
    }
    if (fields->size() != runs_file_columns().size()) {
      fail(file, line_number,
           "has " + std::to_string(fields->size()) + " fields, not " + std::to_string(runs_file_columns().size()));
    }
    RunResult result = parse_run_result({runs_file_columns(), *fields, file.string(), line_number});
    if (!keys.insert(result.key()).second) {
      fail(file, line_number,
           "repeats run " + std::to_string(result.record.run) + " of " + result.record.planner + " in " +
               result.record.scenario);
    }
    results.push_back(std::move(result));
  }
  if (line_number == 0) fail(file, 1, "is empty: no header");
  return results;
}

std::string header_line() { return csv_line(runs_file_columns()); }

}  // namespace

const std::vector<std::string>& runs_file_columns() {
  static const std::vector<std::string> columns = [] {
    // The status stands where it stood before the primitive work's columns were added.
    std::vector<std::string> names = run_record_columns();
    const auto work = names.end() - static_cast<std::ptrdiff_t>(primitive_work_columns().size());
    names.insert(work, "status");
    return names;
  }();
  return columns;
}

std::size_t runs_file_column(std::string_view name) {
  const auto& columns = runs_file_columns();
  const auto found = std::ranges::find(columns, name);
  if (found == columns.end()) throw std::invalid_argument("runs.csv has no column '" + std::string(name) + "'");
  return static_cast<std::size_t>(found - columns.begin());
}

RunKey RunRow::key() const {
  return {values[scenario_column], values[planner_column], parse_run(values[run_column]).value_or(-1)};
}

std::string status_text(RunStatus status, std::string_view detail) {
  if (status == RunStatus::ok) return std::string(status_ok);
  const auto found = std::ranges::find(failure_prefixes, status, &FailurePrefix::status);
  return std::string(found->prefix) + std::string(detail);
}

RunResult parse_run_result(const RowText& row) {
  const std::string& status = row.value("status");
  RunResult result;
  if (status != status_ok) {
    const auto found = std::ranges::find_if(
        failure_prefixes, [&status](const FailurePrefix& failure) { return status.starts_with(failure.prefix); });
    if (found == std::end(failure_prefixes)) {
      row.refuse("status", "'" + status + "' is neither ok nor an error, a crash or a timeout");
    }
    result.status = found->status;
    result.status_detail = status.substr(found->prefix.size());
  }
  result.record = parse_run_record(row, result.ok() ? RecordPart::whole : RecordPart::key_and_seed);
  return result;
}

RunRow row_of(const RunResult& result) {
  if (result.ok()) return ok_row(result.record);
  return failed_row(result.key(), result.record.seed, status_text(result.status, result.status_detail));
}

RunRow ok_row(const RunRecord& record) {
  RunRow row{run_record_values(record)};
  row.values.insert(row.values.begin() + static_cast<std::ptrdiff_t>(runs_file_column("status")),
                    std::string(status_ok));
  return row;
}

RunRow failed_row(const RunKey& key, std::uint64_t seed, std::string status) {
  RunRow row{std::vector<std::string>(runs_file_columns().size())};
  row.values[scenario_column] = key.scenario;
  row.values[planner_column] = key.planner;
  row.values[run_column] = std::to_string(key.run);
  row.values[seed_column] = std::to_string(seed);
  row.values[runs_file_column("status")] = std::move(status);
  return row;
}

RunRow error_row(const RunKey& key, std::uint64_t seed, std::string_view message) {
  return failed_row(key, seed, std::string(status_error_prefix) + std::string(message));
}

std::vector<RunResult> read_run_results(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!text.empty() && !text.ends_with('\n')) {
    fail(file, static_cast<std::size_t>(std::ranges::count(text, '\n')) + 1,
         "ends in a partial row (an experiment was stopped); rerun it to complete the file");
  }
  return parse_rows(text, file, OlderColumns::read);
}

std::vector<RunRow> read_runs_file(const fs::path& file) {
  std::vector<RunRow> rows;
  for (const RunResult& result : read_run_results(file)) rows.push_back(row_of(result));
  return rows;
}

void write_runs_file(const fs::path& file, const std::vector<RunRow>& rows) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << header_line();
  for (const RunRow& row : rows) out << csv_line(row.values);
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

RunsFileWriter::RunsFileWriter(const fs::path& file, Existing existing) : file_(file) {
  descriptor_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (descriptor_ < 0) throw std::runtime_error(system_problem(file.string() + ": cannot be opened"));
  try {
    if (!lock_within(descriptor_, std::chrono::seconds(1))) {
      throw std::runtime_error(file.string() + ": in use by another replan experiment");
    }
    std::string text;
    char buffer[1 << 16];
    for (off_t offset = 0;;) {
      const ssize_t count = ::pread(descriptor_, buffer, sizeof buffer, offset);
      if (count < 0) throw std::runtime_error(system_problem(file.string() + ": cannot be read"));
      if (count == 0) break;
      text.append(buffer, static_cast<std::size_t>(count));
      offset += count;
    }
    // A run killed mid-write leaves a line without its end: drop it, the run reruns.
    std::size_t complete = 0;
    if (const std::size_t last_end = text.rfind('\n'); existing == Existing::keep && last_end != std::string::npos) {
      complete = last_end + 1;
    }
    if (complete < text.size() && ::ftruncate(descriptor_, static_cast<off_t>(complete)) != 0) {
      throw std::runtime_error(system_problem(file.string() + ": cannot be truncated"));
    }
    text.resize(complete);
    if (text.empty()) {
      write_all(header_line());
    } else {
      for (const RunResult& result : parse_rows(text, file, OlderColumns::refuse)) recorded_.insert(result.key());
    }
  } catch (...) {
    ::close(descriptor_);
    throw;
  }
}

RunsFileWriter::~RunsFileWriter() { ::close(descriptor_); }

void RunsFileWriter::append(const RunRow& row) {
  const std::string line = csv_line(row.values);
  const std::lock_guard lock(mutex_);
  write_all(line);
}

void RunsFileWriter::write_all(std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = ::write(descriptor_, text.data(), text.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(system_problem(file_.string() + ": cannot be written"));
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
}

}  // namespace replan::experiments
