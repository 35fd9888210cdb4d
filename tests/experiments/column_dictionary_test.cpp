#include "experiments/runner/column_dictionary.h"

#include <catch2/catch.hpp>
#include <sstream>

#include "experiments/report/report.h"
#include "experiments/runner/experiment.h"
#include "geometry/base/csv.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using replan::test_support::contents;
using replan::test_support::fresh_folder;
using replan::test_support::source;

namespace {

std::vector<std::string> header_of(const fs::path& csv) {
  const std::string text = contents(csv);
  const auto fields = replan::split_csv_line(text.substr(0, text.find('\n')));
  REQUIRE(fields);
  return *fields;
}

// The row of `column` in the section of `file`, e.g. "| `time_mean` | simulated seconds | ... |".
std::string dictionary_row(const std::string& dictionary, const std::string& file, const std::string& column) {
  const std::size_t section = dictionary.find("\n## " + file + "\n");
  if (section == std::string::npos) return {};
  const std::size_t next = dictionary.find("\n## ", section + 1);
  const std::size_t row = dictionary.find("| `" + column + "` |", section);
  if (row == std::string::npos || row > next) return {};
  return dictionary.substr(row, dictionary.find('\n', row) - row);
}

void check_documented(const fs::path& folder, const std::string& file) {
  const std::string dictionary = contents(folder / "COLUMNS.md");
  for (const std::string& column : header_of(folder / file)) {
    INFO(file << " column " << column);
    const std::string row = dictionary_row(dictionary, file, column);
    REQUIRE_FALSE(row.empty());
    // Three cells after the name: unit (may be empty), then a meaning of some words.
    const std::size_t meaning = row.rfind(" | ", row.size() - 3);
    CHECK(row.size() - meaning > 12);
  }
}

}  // namespace

TEST_CASE("replan report documents every column of runs.csv and summary.csv in COLUMNS.md", "[report][columns]") {
  const fs::path folder = fresh_folder("columns-report");
  fs::copy_file(source("tests/data/experiments/runs-small.csv"), folder / "runs.csv");
  replan::experiments::ReportOptions options;
  options.folder = folder;
  replan::experiments::write_report(options);
  check_documented(folder, "runs.csv");
  check_documented(folder, "summary.csv");
  const std::string dictionary = contents(folder / "COLUMNS.md");
  CHECK_THAT(dictionary, Catch::Contains("| `time_to_goal` | simulated seconds |"));
  CHECK_THAT(dictionary, Catch::Contains("| `planning_cpu_seconds` | CPU seconds (real, measured) |"));
  CHECK_THAT(dictionary, Catch::Contains("| `success_rate` | percent (0 to 100) |"));
  fs::remove_all(folder);
}

TEST_CASE("replan experiment writes COLUMNS.md beside runs.csv", "[runner][columns]") {
  const fs::path folder = fresh_folder("columns-experiment");
  replan::experiments::ExperimentOptions options;
  options.files = {source("tests/data/experiments/tiny.toml")};
  options.out = folder;
  options.jobs = 1;
  std::ostringstream log;
  replan::experiments::run_experiment(options, log, replan::experiments::ProgressLine::Style::log_lines);
  check_documented(folder, "runs.csv");
  CHECK(dictionary_row(contents(folder / "COLUMNS.md"), "summary.csv", "runs").empty());
  fs::remove_all(folder);
}
