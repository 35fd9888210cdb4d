// A row of runs.csv read back: every record that run_record_values() writes reads back as
// itself, bit for bit, and every value it could not have written is refused with the
// file, line and column at fault.
#include "experiments/sim/run_record_row.h"

#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <random>

#include "experiments/runner/experiment_runs_file.h"
#include "geometry/base/csv.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using namespace replan::experiments;

namespace {

// Doubles at the edges of the format, and ones whose shortest decimal is long.
const std::vector<double> awkward_doubles{0.0,
                                          -0.0,
                                          std::numeric_limits<double>::denorm_min(),
                                          std::numeric_limits<double>::min(),
                                          std::numeric_limits<double>::max(),
                                          -std::numeric_limits<double>::max(),
                                          0.1,
                                          1.0 / 3.0,
                                          std::nextafter(1.0, 2.0),
                                          -1e-300,
                                          123456.789,
                                          9007199254740993.0};
const std::vector<std::uint64_t> awkward_counts{0, 1, 9007199254740993, std::numeric_limits<std::uint64_t>::max()};
const std::vector<std::string> awkward_names{"dynamic-map1", "a, \"quoted\" name", "", "ompl:RRTConnect"};

template <typename Value>
const Value& pick(const std::vector<Value>& values, std::mt19937_64& random) {
  return values[random() % values.size()];
}

std::optional<double> pick_optional(std::mt19937_64& random) {
  if (random() % 3 == 0) return std::nullopt;
  return pick(awkward_doubles, random);
}

RunRecord random_record(std::mt19937_64& random) {
  RunRecord record;
  record.scenario = pick(awkward_names, random);
  record.planner = pick(awkward_names, random);
  record.run = random() % 2 == 0 ? static_cast<int>(random() % 100) : std::numeric_limits<int>::max();
  record.seed = pick(awkward_counts, random);
  record.success = random() % 2 == 0;
  record.success_without_contact = random() % 2 == 0;
  record.time_to_goal = pick_optional(random);
  // A successful run always has its time to goal.
  if (record.success && !record.time_to_goal) record.time_to_goal = pick(awkward_doubles, random);
  record.collision_checks = pick(awkward_counts, random);
  record.lookups = pick(awkward_counts, random);
  record.path_length = pick(awkward_doubles, random);
  record.planning_cpu_seconds = pick(awkward_doubles, random);
  record.stalled_seconds = pick(awkward_doubles, random);
  record.restarts = pick(awkward_counts, random);
  record.contacts = pick(awkward_counts, random);
  record.first_contact_time = pick_optional(random);
  record.min_clearance = pick_optional(random);
  record.ticks = pick(awkward_counts, random);
  record.peak_rss_mib = pick_optional(random);
  return record;
}

// Bit for bit: == would call 0 and -0 the same.
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same_bits(*a, *b));
}

void check_same(const RunRecord& read, const RunRecord& written) {
  CHECK(read == written);
  CHECK(same_bits(read.time_to_goal, written.time_to_goal));
  CHECK(same_bits(read.path_length, written.path_length));
  CHECK(same_bits(read.planning_cpu_seconds, written.planning_cpu_seconds));
  CHECK(same_bits(read.stalled_seconds, written.stalled_seconds));
  CHECK(same_bits(read.first_contact_time, written.first_contact_time));
  CHECK(same_bits(read.min_clearance, written.min_clearance));
  CHECK(same_bits(read.peak_rss_mib, written.peak_rss_mib));
}

// The values through a CSV line and back, as a file holds them.
std::vector<std::string> through_csv(const std::vector<std::string>& values) {
  std::string line = replan::csv_line(values);
  line.pop_back();
  return replan::split_csv_line(line).value();
}

// A well-formed ok row of runs.csv.
std::vector<std::string> ok_values() {
  RunRecord record;
  record.scenario = "tiny";
  record.planner = "rrt";
  record.run = 3;
  record.seed = 7;
  record.success = true;
  record.time_to_goal = 12.5;
  record.path_length = 40;
  return replan::experiments::ok_row(record).values;
}

std::string refusal(const std::vector<std::string>& columns, const std::vector<std::string>& values) {
  try {
    parse_run_result({columns, values, "runs.csv", 7});
  } catch (const std::exception& error) {
    return error.what();
  }
  return "accepted";
}

std::string refusal_of(const std::string& column, const std::string& value, std::vector<std::string> values) {
  values[replan::experiments::runs_file_column(column)] = value;
  return refusal(replan::experiments::runs_file_columns(), values);
}

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

}  // namespace

TEST_CASE("a record's values read back as the same record, bit for bit", "[run-record-row]") {
  std::mt19937_64 random(20091);
  const auto& columns = replan::experiments::run_record_columns();
  for (int i = 0; i < 2000; ++i) {
    const RunRecord written = random_record(random);
    const std::vector<std::string> values = through_csv(replan::experiments::run_record_values(written));
    check_same(parse_run_record({columns, values, "runs.csv", 2}), written);
  }
}

TEST_CASE("a row's columns are found by name, in any order", "[run-record-row]") {
  std::mt19937_64 random(4);
  const RunRecord written = random_record(random);
  std::vector<std::string> columns = replan::experiments::run_record_columns();
  std::vector<std::string> values = replan::experiments::run_record_values(written);
  std::reverse(columns.begin(), columns.end());
  std::reverse(values.begin(), values.end());
  check_same(parse_run_record({columns, values, "runs.csv", 2}), written);
}

TEST_CASE("a row's status reads back as how the run ended, with its detail", "[run-record-row]") {
  const auto read_back = [](const replan::experiments::RunRow& row) {
    return parse_run_result({replan::experiments::runs_file_columns(), through_csv(row.values), "runs.csv", 2});
  };
  const RunResult ok = read_back(replan::experiments::RunRow{ok_values()});
  CHECK(ok.status == RunStatus::ok);
  CHECK(ok.status_detail.empty());
  CHECK(ok.record.time_to_goal == 12.5);

  const replan::experiments::RunKey key{"tiny", "rrt", 4};
  const RunResult thrown = read_back(replan::experiments::error_row(key, 9, "a, \"quoted\" message"));
  CHECK(thrown.status == RunStatus::error);
  CHECK(thrown.status_detail == "a, \"quoted\" message");
  CHECK(thrown.key() == key);
  CHECK(thrown.record.seed == 9);
  CHECK_FALSE(thrown.record.success);
  CHECK_FALSE(thrown.record.time_to_goal);

  const RunResult crashed = read_back(replan::experiments::failed_row(key, 9, "crashed: SIGSEGV (signal 11)"));
  CHECK(crashed.status == RunStatus::crashed);
  CHECK(crashed.status_detail == "SIGSEGV (signal 11)");
  const RunResult timed_out = read_back(replan::experiments::failed_row(key, 9, "timeout: killed after 5 s"));
  CHECK(timed_out.status == RunStatus::timeout);
  CHECK(timed_out.status_detail == "killed after 5 s");

  for (const RunResult& result : {ok, thrown, crashed, timed_out})
    CHECK(read_back(replan::experiments::row_of(result)) == result);
  CHECK(replan::experiments::row_of(crashed).values[replan::experiments::runs_file_column("status")] ==
        "crashed: SIGSEGV (signal 11)");
}

TEST_CASE("a value run_record_values could not have written is refused, naming its column", "[run-record-row]") {
  const std::vector<std::string> ok = ok_values();
  CHECK(refusal(replan::experiments::runs_file_columns(), ok) == "accepted");
  CHECK(refusal_of("run", "-1", ok) == "runs.csv:7: column run: '-1' is not a whole number from 0 to 2147483647");
  CHECK_THAT(refusal_of("run", "1.5", ok), Catch::StartsWith("runs.csv:7: column run: '1.5' is not a whole number"));
  CHECK_THAT(refusal_of("run", "2147483648", ok), Catch::StartsWith("runs.csv:7: column run: "));
  CHECK_THAT(refusal_of("seed", "-3", ok), Catch::StartsWith("runs.csv:7: column seed: '-3' is not a whole"));
  CHECK_THAT(refusal_of("seed", "18446744073709551616", ok), Catch::StartsWith("runs.csv:7: column seed: "));
  CHECK_THAT(refusal_of("collision_checks", "-1", ok), Catch::StartsWith("runs.csv:7: column collision_checks: "));
  CHECK_THAT(refusal_of("lookups", "+5", ok), Catch::StartsWith("runs.csv:7: column lookups: "));
  CHECK_THAT(refusal_of("restarts", " 5", ok), Catch::StartsWith("runs.csv:7: column restarts: "));
  CHECK_THAT(refusal_of("contacts", "2e3", ok), Catch::StartsWith("runs.csv:7: column contacts: "));
  CHECK_THAT(refusal_of("ticks", "", ok), Catch::StartsWith("runs.csv:7: column ticks: '' is not a whole"));
  CHECK(refusal_of("path_length", "NaN", ok) ==
        "runs.csv:7: column path_length: 'NaN' is not finite (NaN or infinity)");
  CHECK_THAT(refusal_of("min_clearance", "inf", ok), Catch::StartsWith("runs.csv:7: column min_clearance: 'inf'"));
  CHECK_THAT(refusal_of("time_to_goal", "1e999", ok), Catch::Contains("column time_to_goal: '1e999' is out of"));
  CHECK_THAT(refusal_of("time_to_goal", "", ok),
             Catch::Equals("runs.csv:7: column time_to_goal: is empty for a successful run"));
  CHECK_THAT(refusal_of("planning_cpu_seconds", "", ok),
             Catch::Equals("runs.csv:7: column planning_cpu_seconds: is empty; it is always measured"));
  CHECK_THAT(refusal_of("peak_rss_mib", "-", ok), Catch::StartsWith("runs.csv:7: column peak_rss_mib: "));
  CHECK_THAT(refusal_of("stalled_seconds", "1.5s", ok), Catch::StartsWith("runs.csv:7: column stalled_seconds: "));
  CHECK_THAT(refusal_of("success", "yes", ok),
             Catch::Equals("runs.csv:7: column success: 'yes' is neither true nor false"));
  CHECK_THAT(refusal_of("success_without_contact", "", ok), Catch::StartsWith("runs.csv:7: column success_without"));
  CHECK_THAT(refusal_of("status", "fine", ok), Catch::StartsWith("runs.csv:7: column status: 'fine' is neither ok"));
  CHECK_THAT(refusal_of("status", "error:", ok), Catch::StartsWith("runs.csv:7: column status: "));

  const std::vector<std::string> failed = replan::experiments::error_row({"tiny", "rrt", 4}, 9, "it threw").values;
  CHECK(refusal(replan::experiments::runs_file_columns(), failed) == "accepted");
  CHECK(refusal_of("ticks", "3", failed) ==
        "runs.csv:7: column ticks: holds a value, but the run failed before measuring");
  CHECK_THAT(refusal_of("seed", "", failed), Catch::StartsWith("runs.csv:7: column seed: "));

  std::vector<std::string> columns = replan::experiments::runs_file_columns();
  std::vector<std::string> values = ok;
  const std::size_t lookups = replan::experiments::runs_file_column("lookups");
  columns.erase(columns.begin() + static_cast<std::ptrdiff_t>(lookups));
  values.erase(values.begin() + static_cast<std::ptrdiff_t>(lookups));
  CHECK(refusal(columns, values) == "runs.csv:7: column lookups is missing");
}

TEST_CASE("every reader of runs.csv refuses a bad value with its file, line and column", "[run-record-row]") {
  const fs::path folder = replan::test_support::fresh_folder("run-record-row");
  const fs::path file = folder / "runs.csv";
  std::vector<std::string> bad = ok_values();
  bad[replan::experiments::runs_file_column("lookups")] = "-5";
  write_file(file, replan::csv_line(replan::experiments::runs_file_columns()) + replan::csv_line(ok_values()) +
                       replan::csv_line(bad));
  const std::string expected = file.string() + ":3: column lookups: '-5' is not a whole number";
  CHECK_THROWS_WITH(replan::experiments::read_run_results(file), Catch::StartsWith(expected));
  // Resuming an experiment reads the same way.
  CHECK_THROWS_WITH(replan::experiments::RunsFileWriter(file, replan::experiments::RunsFileWriter::Existing::keep),
                    Catch::StartsWith(expected));
}

// runs-small.csv was written before runs.csv had peak_rss_mib (its header ends with ticks
// and status): its reports still read it, an experiment does not append to it.
TEST_CASE("a runs.csv without peak_rss_mib reads with the memory unmeasured, and is not resumed", "[run-record-row]") {
  const fs::path folder = replan::test_support::fresh_folder("run-record-row-older");
  const fs::path file = folder / "runs.csv";
  fs::copy_file(replan::test_support::source("tests/data/experiments/runs-small.csv"), file);
  const std::vector<replan::experiments::RunResult> results = replan::experiments::read_run_results(file);
  REQUIRE(results.size() == 16);
  CHECK(results.front().record.scenario == "dynamic-map1");
  CHECK(std::ranges::none_of(results, [](const auto& result) { return result.record.peak_rss_mib.has_value(); }));
  CHECK(replan::experiments::read_runs_file(file).front().value("peak_rss_mib").empty());
  // Older still than the primitive work's columns, which read empty too.
  CHECK(std::ranges::none_of(results, [](const auto& result) { return result.record.cells_walked.has_value(); }));
  CHECK(replan::experiments::read_runs_file(file).front().value("points_visited").empty());
  CHECK_THROWS_WITH(
      replan::experiments::RunsFileWriter(file, replan::experiments::RunsFileWriter::Existing::keep),
      Catch::Contains(
          "runs.csv:1: was written by an older replan, without the peak_rss_mib and primitive work columns"));
  fs::remove_all(folder);
}
