// The OMPL benchmark log export, read back by OMPL's own ompl_benchmark_statistics into
// its SQLite database, which Python's sqlite3 then queries.
#include "experiments/report/ompl_export.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "experiments/runner/experiment_manifest.h"
#include "experiments/runner/experiment_runs_file.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using replan::experiments::RunRecord;

namespace {

RunRecord record(const std::string& scenario, const std::string& planner, int run, bool success) {
  RunRecord r;
  r.scenario = scenario;
  r.planner = planner;
  r.run = run;
  r.seed = 1;
  r.success = success;
  r.success_without_contact = success;
  if (success) r.time_to_goal = 6.5 + run;
  r.collision_checks = 1000 + static_cast<std::uint64_t>(run);
  r.lookups = 200;
  r.path_length = 930.25;
  r.planning_cpu_seconds = 0.125;
  r.ticks = 140;
  r.peak_rss_mib = 42.5;
  return r;
}

fs::path exported_folder(const std::string& name) {
  const fs::path folder = replan::test_support::fresh_folder(name);
  std::vector<replan::experiments::RunRow> rows;
  for (int run = 0; run < 3; ++run) {
    rows.push_back(replan::experiments::ok_row(record("static-map1", "rrt-connect", run, true)));
    rows.push_back(replan::experiments::ok_row(record("static-map1", "ompl:RRTConnect", run, run != 2)));
  }
  rows.push_back(replan::experiments::ok_row(record("dynamic-map1", "rrt-connect", 0, true)));
  rows.push_back(replan::experiments::error_row({"dynamic-map1", "rrt-connect", 1}, 1, "it threw"));
  replan::experiments::write_runs_file(folder / "runs.csv", rows);
  // static-map1's time limit is known, dynamic-map1's is not.
  replan::experiments::Manifest manifest;
  replan::experiments::ScenarioSettings settings;
  settings.keys["cutoff_seconds"] = "60";
  manifest.add_scenario("static-map1", settings);
  replan::experiments::ManifestInvocation invocation = replan::experiments::start_invocation("experiment");
  invocation.run_memory_mib = 2048;
  manifest.invocations.push_back(invocation);
  replan::experiments::write_manifest(manifest, folder);
  return folder;
}

}  // namespace

TEST_CASE("export-ompl writes one log a scenario in OMPL's benchmark format", "[export-ompl]") {
  const fs::path folder = exported_folder("export-ompl-logs");
  const auto logs = replan::experiments::export_ompl_logs(folder);
  REQUIRE(logs.size() == 2);
  CHECK(logs[0] == folder / "ompl" / "dynamic-map1.log");
  const std::string log = replan::test_support::contents(folder / "ompl" / "static-map1.log");
  CHECK_THAT(log, Catch::Contains("\nExperiment static-map1\n1 experiment properties\n"));
  CHECK_THAT(log, Catch::Contains("\n60 seconds per run\n2048 MB per run\n"));
  CHECK_THAT(log, Catch::Contains("\n2 planners\nompl:RRTConnect\n0 common properties\n16 properties for each run\n"
                                  "time REAL\nmemory REAL\nsolved BOOLEAN\n"));
  // Run 0 solved: OMPL's time is the planning CPU time, not the 6.5 simulated seconds
  // to the goal, which follows the solution length.
  CHECK_THAT(log, Catch::Contains("\n0.125; 42.5; 1; 1; 1000; 200; 930.25; 6.5; 0; ; ; 0; 0; 0; 140; 0; \n"));
  // Run 2 of OMPL's RRT-Connect reached no goal: the time limit, not solved, no time to goal.
  CHECK_THAT(log, Catch::Contains("\n60; 42.5; 0; 0; 1002; 200; 930.25; ; 0; ; ; 2; 0; 0; 140; 0; \n"));
  // Without a time limit to carry, the run that threw has no time; nor memory, unmeasured.
  const std::string unknown_limit = replan::test_support::contents(folder / "ompl" / "dynamic-map1.log");
  CHECK_THAT(unknown_limit, Catch::Contains("\n0 seconds per run\n"));
  CHECK_THAT(unknown_limit, Catch::Contains("\n; ; 0; 0; ; ; ; ; ; ; ; 1; ; ; ; 1; \n"));
  fs::remove_all(folder);
}

#ifdef REPLAN_OMPL_BENCHMARK_STATISTICS
TEST_CASE("OMPL's ompl_benchmark_statistics builds its database from the export", "[export-ompl]") {
  const fs::path folder = exported_folder("export-ompl-database");
  const auto logs = replan::experiments::export_ompl_logs(folder);
  const fs::path database = folder / "benchmark.db";
  std::string command = std::string(REPLAN_OMPL_BENCHMARK_STATISTICS) + " -d " + database.string();
  for (const fs::path& log : logs) command += " " + log.string();
  REQUIRE(std::system((command + " > " + (folder / "statistics.out").string()).c_str()) == 0);
  const fs::path answer = folder / "answer.txt";
  std::ofstream(folder / "query.py")
      << "import sqlite3, sys\n"
         "c = sqlite3.connect(sys.argv[1])\n"
         "print(c.execute('select count(*) from experiments').fetchone()[0])\n"
         "print(c.execute('select count(*) from plannerConfigs').fetchone()[0])\n"
         "print(c.execute('select count(*) from runs').fetchone()[0])\n"
         "print(c.execute(\"select sum(solved), sum(collision_checks), count(time), max(time), sum(memory)\"\n"
         "                \" from runs join plannerConfigs p\"\n"
         "                \" on p.id = plannerid where p.name = 'ompl:RRTConnect'\").fetchone())\n"
         "print(c.execute(\"select run_status, solved, time from runs join experiments e on e.id = experimentid\"\n"
         "                \" where e.name = 'dynamic-map1' order by run\").fetchall())\n";
  REQUIRE(std::system(("python3 " + (folder / "query.py").string() + " " + database.string() + " > " + answer.string())
                          .c_str()) == 0);
  // Two experiments; two planner configurations (OMPL's database shares rrt-connect's
  // between the scenarios, its settings being the same); eight runs; OMPL's RRT-Connect solved 2 of 3 with 1000 + 1001
  // + 1002 checks, each run timed (the unsolved one at the 60 s limit) in 3 * 42.5 MB;
  // dynamic-map1's first run planned 0.125 s, its second threw: status error (1), not
  // solved, no time.
  CHECK(replan::test_support::contents(answer) ==
        "2\n2\n8\n(2, 3003, 3, 60.0, 127.5)\n[(0, 1, 0.125), (1, 0, None)]\n");
  fs::remove_all(folder);
}
#endif
