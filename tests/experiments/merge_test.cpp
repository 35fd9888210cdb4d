#include "experiments/runner/merge.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>

#include "experiments/runner/experiment.h"
#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/experiment_runs_file.h"
#include "experiments/runner/experiment_shard.h"
#include "support/run_rows.h"
#include "support/scratch_folder.h"

namespace fs = std::filesystem;
using namespace replan::experiments;

namespace {

const replan::test_support::ScratchFolder scratch("merge-test");

replan::experiments::ExperimentOutcome run_tiny(const fs::path& out, std::optional<std::string> shard = {}) {
  ExperimentOptions options;
  options.files = {fs::path(REPLAN_SOURCE_DIR) / "tests/data/experiments/tiny.toml"};
  options.out = out;
  options.jobs = 2;
  options.shard = std::move(shard);
  std::ostringstream log;
  return run_experiment(options, log, ProgressLine::Style::log_lines);
}

}  // namespace

TEST_CASE("shards merged equal the unsharded run, row for row and in order", "[runner]") {
  const fs::path whole = scratch.fresh("whole");
  const fs::path first = scratch.fresh("shard-1");
  const fs::path second = scratch.fresh("shard-2");
  const fs::path merged = scratch.fresh("merged");
  run_tiny(whole);
  CHECK(run_tiny(first, "1/2").planned == 6);
  CHECK(run_tiny(second, "2/2").planned == 6);
  const auto outcome = merge_folders(merged, {second, first});
  CHECK(outcome.rows == 12);
  CHECK(outcome.duplicates == 0);
  auto expected = replan::test_support::results_without_machine_measures(whole);
  std::ranges::sort(expected, {}, &replan::experiments::RunResult::key);
  CHECK(replan::test_support::results_without_machine_measures(merged) == expected);  // merged rows come sorted

  const auto manifest = replan::experiments::read_manifest(merged);
  REQUIRE(manifest);
  CHECK(manifest->experiments.size() == 1);
  REQUIRE(manifest->invocations.size() == 3);
  CHECK(manifest->invocations[0].shard == "2/2");
  CHECK(manifest->invocations[2].command == "merge");
  CHECK(manifest->invocations[2].sources.size() == 2);

  SECTION("a run in two folders with the same results is kept once") {
    const fs::path again = scratch.fresh("merged-again");
    CHECK(merge_folders(again, {whole, first}).duplicates == 6);
    CHECK(replan::test_support::results_without_machine_measures(again) == expected);
  }
  SECTION("a run in two folders with different results is refused") {
    auto rows = read_runs_file(first / "runs.csv");
    rows[0].values[replan::experiments::runs_file_column("ticks")] = "1";
    replan::experiments::write_runs_file(first / "runs.csv", rows);
    const fs::path refused = scratch.fresh("merged-refused");
    CHECK_THROWS_WITH(merge_folders(refused, {whole, first}), Catch::Contains("differs") && Catch::Contains("ticks"));
    CHECK_FALSE(fs::exists(refused / "runs.csv"));
  }
  SECTION("a folder that holds runs already is not overwritten") {
    CHECK_THROWS_WITH(merge_folders(whole, {first, second}), Catch::Contains("already holds"));
  }
}

TEST_CASE("sharding with --shard K/N puts every run in exactly one part", "[runner]") {
  const auto shard = parse_shard("2/3");
  CHECK(shard.index == 2);
  CHECK(shard.count == 3);
  CHECK(shard.holds(1));
  CHECK(shard.holds(4));
  CHECK_FALSE(shard.holds(2));
  for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "2", "1/2/3", "-1/2", ""}) {
    CHECK_THROWS_AS(parse_shard(bad), std::invalid_argument);
  }
}
