#include "experiments/runner/runs_comparison.h"

#include <catch2/catch.hpp>
#include <sstream>

using namespace replan::experiments;

namespace {

RunRow row(const std::string& planner, int run, std::uint64_t checks, double cpu_seconds, double memory_mib) {
  RunRecord record;
  record.scenario = "dynamic-map1";
  record.planner = planner;
  record.run = run;
  record.collision_checks = checks;
  record.planning_cpu_seconds = cpu_seconds;
  record.peak_rss_mib = memory_mib;
  return ok_row(record);
}

}  // namespace

TEST_CASE("runs that differ only in what the machine measured are the same runs, in any order", "[compare]") {
  const std::vector<RunRow> before{row("drrt-adv", 0, 100, 0.5, 12), row("drrt-adv", 1, 200, 0.7, 13)};
  const std::vector<RunRow> after{row("drrt-adv", 1, 200, 0.2, 40), row("drrt-adv", 0, 100, 0.1, 41)};
  const RunsComparison comparison = compare_runs(before, after);
  CHECK(comparison.identical());
  CHECK(comparison.ignored_columns == std::vector<std::string>{"planning_cpu_seconds", "peak_rss_mib"});
  std::ostringstream out;
  write_runs_comparison(comparison, 10, out);
  CHECK(out.str() ==
        "before 2 rows, after 2, in both 2, differing 0 (every column but planning_cpu_seconds, peak_rss_mib)\n");
}

TEST_CASE("a changed count and runs in one file only are found and listed", "[compare]") {
  const std::vector<RunRow> before{row("drrt-adv", 0, 100, 0.5, 12), row("drrt-adv", 1, 200, 0.5, 12),
                                   row("mprrt-adv", 0, 300, 0.5, 12)};
  const std::vector<RunRow> after{row("drrt-adv", 0, 101, 0.5, 12), row("drrt-adv", 1, 200, 0.5, 12),
                                  row("rrt-epn", 0, 300, 0.5, 12)};
  const RunsComparison comparison = compare_runs(before, after);
  CHECK_FALSE(comparison.identical());
  REQUIRE(comparison.differing.size() == 1);
  CHECK(comparison.differing[0].key == RunKey{"dynamic-map1", "drrt-adv", 0});
  REQUIRE(comparison.differing[0].columns.size() == 1);
  CHECK(comparison.differing[0].columns[0].column == "collision_checks");
  CHECK(comparison.only_before == std::vector<RunKey>{{"dynamic-map1", "mprrt-adv", 0}});
  CHECK(comparison.only_after == std::vector<RunKey>{{"dynamic-map1", "rrt-epn", 0}});

  std::ostringstream all, first_two;
  write_runs_comparison(comparison, 10, all);
  CHECK(all.str() ==
        "before 3 rows, after 3, in both 2, differing 1 (every column but planning_cpu_seconds, peak_rss_mib)\n"
        "  only before: dynamic-map1 / mprrt-adv / run 0\n"
        "  only after: dynamic-map1 / rrt-epn / run 0\n"
        "  dynamic-map1 / drrt-adv / run 0: collision_checks '100' -> '101';\n");
  write_runs_comparison(comparison, 2, first_two);
  CHECK(first_two.str().ends_with("  only after: dynamic-map1 / rrt-epn / run 0\n  and 1 more\n"));
}
