file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp
                                             ${CMAKE_CURRENT_SOURCE_DIR}/architecture/*.cpp)
# OMPL's planners are tested when replan is built with them.
if(NOT OMPL_FOUND)
  list(FILTER test_sources EXCLUDE REGEX "/planners/ompl/")
endif()
add_executable(replan_tests main.cpp ${test_sources} ${support_sources})
target_include_directories(replan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(OMPL_FOUND)
  target_link_libraries(replan_tests PRIVATE replan_ompl_dependency)  # the OMPL bridge's own headers
endif()
target_link_libraries(replan_tests PRIVATE replan_experiments
                                           CGAL::CGAL PkgConfig::GMPXX Catch2::Catch2 nlohmann_json::nlohmann_json)
target_compile_definitions(replan_tests PRIVATE REPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(REPLAN_SANITIZE)
  target_compile_definitions(replan_tests PRIVATE REPLAN_SANITIZED_TESTS)
endif()
# OMPL's script that reads benchmark logs into SQLite (Debian's ompl-demos), for the export test.
find_program(REPLAN_OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)
if(REPLAN_OMPL_BENCHMARK_STATISTICS)
  target_compile_definitions(replan_tests PRIVATE REPLAN_OMPL_BENCHMARK_STATISTICS="${REPLAN_OMPL_BENCHMARK_STATISTICS}")
endif()

include(Catch)
# OMPL's own leaks are not ours to fix (support/lsan-ompl.supp says which).
catch_discover_tests(replan_tests PROPERTIES ENVIRONMENT
                     "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/support/lsan-ompl.supp")

if(REPLAN_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# The command line on bad input: a clear message naming file and line, a non-zero exit.
function(add_cli_failure name expected_error)
  add_test(NAME cli_${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/expect_failure.sh "${expected_error}"
                                    $<TARGET_FILE:replan> ${ARGN}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
add_cli_failure(unknown_scenario_key "unknown_key.toml:3: .*robot_sped"
                run tests/data/scenarios/unknown_key.toml --planner rrt-connect)
add_cli_failure(unknown_planner "no planner named 'rrt-magic'"
                run data/scenarios/static-map1.toml --planner rrt-magic)
add_cli_failure(bad_map "truncated.rmap:[0-9]+: "
                collide --map tests/data/maps/truncated.rmap --segments data/queries/office-demo.txt)
add_cli_failure(experiment_unknown_planner "unknown-planner.toml:3: no planner named 'rrt-magic'"
                experiment tests/data/experiments/unknown-planner.toml --out ${CMAKE_CURRENT_BINARY_DIR}/refused)
add_cli_failure(experiment_bad_shard "shard '3/2' needs 1 <= K <= N"
                experiment tests/data/experiments/tiny.toml --out ${CMAKE_CURRENT_BINARY_DIR}/refused --shard 3/2)
add_cli_failure(figures_without_runs "tests/data/runs.csv: cannot be read" figures tests/data)
add_cli_failure(paper_without_report "tables does not exist: run `replan report" paper tests/data)
add_cli_failure(reproduce_unknown_planner "unknown-planner.toml:3: no planner named 'rrt-magic'"
                reproduce --experiments tests/data/experiments/unknown-planner.toml
                --out ${CMAKE_CURRENT_BINARY_DIR}/refused)
add_test(NAME cli_list_planners COMMAND replan list-planners)
set_tests_properties(cli_list_planners PROPERTIES PASS_REGULAR_EXPRESSION "rrt-connect")
add_test(NAME cli_run_prints_a_record COMMAND replan run data/scenarios/static-map1.toml --planner rrt-connect
         --run 1 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_run_prints_a_record PROPERTIES PASS_REGULAR_EXPRESSION "\"success\":true")
add_cli_failure(verify_bad_line "bad-line.path:3: expected a waypoint"
                verify --map data/maps/office.rmap --path tests/data/paths/bad-line.path)
add_cli_failure(verify_nan "nan.path:2: " verify --map data/maps/office.rmap --path tests/data/paths/nan.path)
add_cli_failure(verify_one_waypoint "one-waypoint.path: a path needs at least two waypoints"
                verify --map data/maps/office.rmap --path tests/data/paths/one-waypoint.path)
add_test(NAME cli_verify_collision_fails COMMAND replan verify --map data/maps/office.rmap
         --path tests/data/paths/through-wall.path WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_verify_collision_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_verify_free_path COMMAND replan verify --map data/maps/office.rmap --path tests/data/paths/free.path
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_verify_free_path PROPERTIES PASS_REGULAR_EXPRESSION "^free: all 2 segments")

# Untrusted numbers and files: refused with a message (issue 17, defects 1-11).
add_cli_failure(verify_infinite_pbm_scale "--pbm-scale: '1e306' is outside"
                verify --map data/maps/office.pbm --path tests/data/paths/free.path --pbm-scale 1e306)
add_cli_failure(collide_infinite_pbm_scale "--pbm-scale: '1e306' is outside"
                collide --map data/maps/office.pbm --segments tests/data/paths/free-query.txt --pbm-scale 1e306)
add_cli_failure(collide_unreadable_segments "/proc/self/mem:1: cannot be read"
                collide --map data/maps/office.rmap --segments /proc/self/mem)
add_cli_failure(verify_unreadable_path "/proc/self/mem: cannot be read"
                verify --map data/maps/office.rmap --path /proc/self/mem)
add_cli_failure(experiment_nan_run_timeout "--run-timeout: 'nan' is not finite"
                experiment tests/data/experiments/tiny.toml --out ${CMAKE_CURRENT_BINARY_DIR}/refused --run-timeout nan)
add_cli_failure(bench_nan_timeout "--timeout: 'nan' is not finite"
                bench data/scenarios/static-map1.toml --timeout nan)
add_cli_failure(bench_scenario_without_map "no-map.toml: names no map" bench tests/data/scenarios/no-map.toml)
add_cli_failure(bench_scen_start_in_wall "start_in_wall.scen:3: the start \\(2.5, 0.5\\) is the centre of a blocked cell"
                bench tests/data/maps/start_in_wall.scen)
add_cli_failure(bench_scen_wrong_size "wrong_size.scen:2: the scenario is for a 7x4 map, but .*small.map is 6x4"
                bench tests/data/maps/wrong_size.scen)
add_cli_failure(bench_huge_timeout "--timeout: '1e10' is outside"
                bench data/scenarios/static-map1.toml --timeout 1e10)
add_cli_failure(run_trace_full_disk "/dev/full: cannot be written"
                run data/scenarios/static-map1.toml --planner rrt-connect --trace /dev/full)
add_cli_failure(run_svg_full_disk "/dev/full: cannot be written"
                run data/scenarios/static-map1.toml --planner rrt-connect --svg /dev/full)
add_cli_failure(run_positions_in_wall "positions_in_wall.moving.txt:3: moving obstacle 1 at \\(5, 3\\)"
                run tests/data/scenarios/positions_in_wall.toml --planner rrt-connect)
add_cli_failure(run_positions_on_robot "positions_on_robot.moving.txt:2: moving obstacle 0 .* starts on the robot"
                run tests/data/scenarios/positions_on_robot.toml --planner rrt-connect)
add_cli_failure(run_positions_huge "positions_huge.moving.txt:2: moving obstacle 0 .* lies inside an obstacle"
                run tests/data/scenarios/positions_huge.toml --planner rrt-connect)
add_cli_failure(run_index_out_of_range "--run: '-1' is outside \\[0, 2147483647\\]"
                run data/scenarios/static-map1.toml --planner rrt-connect --run -1)
add_cli_failure(collide_endless_map "/dev/zero: larger than 64 MiB"
                collide --map /dev/zero --segments tests/data/paths/free-query.txt)

# Exit codes, a contract (README.md, "Exit codes"): 0 success, 1 a collision found, 2 bad
# usage or input.
function(add_cli_exit name status expected_output)
  add_test(NAME cli_exit_${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/expect_exit.sh ${status}
                                         "${expected_output}" $<TARGET_FILE:replan> ${ARGN}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
add_cli_exit(verify_free 0 "^free: all 2 segments" verify --map data/maps/office.rmap --path tests/data/paths/free.path)
add_cli_exit(verify_collision 1 "in collision: "
             verify --map data/maps/office.rmap --path tests/data/paths/through-wall.path)
add_cli_exit(verify_bad_input 2 "bad-line.path:3: "
             verify --map data/maps/office.rmap --path tests/data/paths/bad-line.path)
add_cli_exit(verify_run_free 0 "^free: no contact in [0-9]+ ticks"
             verify --scenario data/scenarios/dynamic-map1.toml --run 1 --trace tests/data/traces/dynamic-map1-run1.csv)
add_cli_exit(verify_run_through_wall 1 "contact at 0.0[0-9]* s: obstacle 0 \\(static\\), penetration"
             verify --scenario data/scenarios/dynamic-map1.toml --run 1 --trace tests/data/traces/through-wall.csv)
add_cli_exit(verify_run_other_trace 2 "not a trace of this run"
             verify --scenario data/scenarios/dynamic-map1.toml --run 2 --trace tests/data/traces/dynamic-map1-run1.csv)
add_cli_exit(verify_run_incomplete 2 "--run is required"
             verify --scenario data/scenarios/dynamic-map1.toml --trace tests/data/traces/dynamic-map1-run1.csv)
add_cli_exit(collide_free 0 "^free$" collide --map data/maps/office.rmap --segments tests/data/paths/free-query.txt)
add_cli_exit(collide_blocked 1 "blocked" collide --map data/maps/office.rmap --segments data/queries/office-demo.txt)
add_cli_exit(collide_bad_map 2 "truncated.rmap:[0-9]+: "
             collide --map tests/data/maps/truncated.rmap --segments data/queries/office-demo.txt)
add_cli_exit(unknown_option 2 "--colour" list-planners --colour)
add_cli_exit(missing_option 2 "--map is required" verify --path tests/data/paths/free.path)
add_cli_exit(bad_number 2 "--run" run data/scenarios/static-map1.toml --planner rrt-connect --run x)
add_cli_exit(missing_file 2 "nowhere.toml" run nowhere.toml --planner rrt-connect)
add_cli_exit(unknown_subcommand 2 "no command named 'frobnicate'" frobnicate)
add_cli_exit(no_subcommand 2 "subcommand")
add_cli_exit(help 0 "Subcommands:" --help)
add_cli_exit(version 0 "^replan " --version)
add_cli_exit(conform_passes 0 "pass  deterministic" conform rrt-connect)
add_cli_exit(conform_unknown_planner 2 "no planner 'rrt-conect'; did you mean 'rrt-connect'" conform rrt-conect)
if(OMPL_FOUND)
  add_cli_failure(ompl_unknown_planner "no OMPL planner named 'ompl:RRTMagic'"
                  run data/scenarios/static-map1.toml --planner ompl:RRTMagic)
  add_cli_failure(ompl_unknown_planner_in_experiment "unknown-ompl-planner.toml:3: no OMPL planner named 'ompl:RRTMagic'"
                  experiment tests/data/experiments/unknown-ompl-planner.toml --out ${CMAKE_CURRENT_BINARY_DIR}/refused)
  add_cli_failure(ompl_unknown_planner_table "ompl_unknown_planner_table.toml:4: \\[planners.ompl:RRTMagic\\]: no OMPL"
                  run tests/data/scenarios/ompl_unknown_planner_table.toml --planner rrt-connect)
  add_test(NAME cli_list_planners_ompl COMMAND replan list-planners)
  set_tests_properties(cli_list_planners_ompl PROPERTIES PASS_REGULAR_EXPRESSION "multistage\n(.*\n)*ompl:RRT\n")
  add_cli_failure(ompl_unknown_parameter "ompl_unknown_parameter.toml:4: .*has no parameter 'rnage'"
                  run tests/data/scenarios/ompl_unknown_parameter.toml --planner ompl:RRTConnect)
  add_cli_failure(ompl_bad_motion_validation "ompl_bad_motion_validation.toml:4: .*must be one of \"certified\""
                  run tests/data/scenarios/ompl_bad_motion_validation.toml --planner ompl:RRTConnect)
  add_test(NAME cli_bench_race COMMAND replan bench data/scenarios/static-map1.toml data/maps/random64-20.map.scen
           --seeds 2 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_bench_race PROPERTIES PASS_REGULAR_EXPRESSION
                       "random64-20.map \\| ompl:RRTConnect,motion_validation=ompl-default \\| [0-9]/2")
else()
  add_cli_failure(ompl_absent "replan was built without OMPL" run data/scenarios/static-map1.toml --planner ompl:RRTConnect)
endif()

# Plugins: the example planner and one built for another interface version, as the
# `replan` program loads them (replan::plugin, as outside the tree).
add_library(replan_example_plugin MODULE ${PROJECT_SOURCE_DIR}/planners/examples/straight-line/straight_line.cpp)
target_link_libraries(replan_example_plugin PRIVATE replan_plugin)
add_library(replan_wrong_version_plugin MODULE install/wrong_version_plugin.cpp)
target_link_libraries(replan_wrong_version_plugin PRIVATE replan_plugin)
# A folder of its own: a folder of $REPLAN_PLUGIN_PATH loads every plugin in it.
set_target_properties(replan_wrong_version_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/wrong-version)
add_dependencies(replan_tests replan_example_plugin replan_wrong_version_plugin)
add_cli_failure(plugin_wrong_version
                "plugin .*libreplan_wrong_version_plugin.so: built for plugin interface version [0-9]+, but this replan has version [0-9]+: rebuild it"
                --plugin $<TARGET_FILE:replan_wrong_version_plugin> list-planners)
add_cli_failure(plugin_missing "plugin-absent.so" list-planners --plugin plugin-absent.so)
add_test(NAME cli_plugin_lists_its_planner COMMAND replan list-planners --plugin $<TARGET_FILE:replan_example_plugin>)
set_tests_properties(cli_plugin_lists_its_planner PROPERTIES PASS_REGULAR_EXPRESSION "multistage\n(.*\n)*straight-line\n")
add_test(NAME cli_plugin_on_path COMMAND ${CMAKE_COMMAND} -E env REPLAN_PLUGIN_PATH=/nonexistent:$<TARGET_FILE_DIR:replan_example_plugin>
                                         $<TARGET_FILE:replan> describe straight-line)
set_tests_properties(cli_plugin_on_path PROPERTIES PASS_REGULAR_EXPRESSION "^straight-line: drives straight")
add_test(NAME cli_plugin_runs COMMAND replan --plugin $<TARGET_FILE:replan_example_plugin> run
         data/scenarios/static-map1.toml --planner straight-line WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_plugin_runs PROPERTIES PASS_REGULAR_EXPRESSION "\"planner\": ?\"straight-line\"")
add_test(NAME cli_describe_multistage COMMAND replan describe multistage)
set_tests_properties(cli_describe_multistage PROPERTIES PASS_REGULAR_EXPRESSION "vicinity = 40.*restart_seconds = 1")
add_cli_failure(describe_misspelt "no planner named 'mutlistage'; did you mean 'multistage'\\?" describe mutlistage)
# Install into a fresh prefix, build the example against it alone, and use it there.
add_test(NAME install_and_plugin COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_and_plugin PROPERTIES TIMEOUT 900 LABELS integration)
# The Slurm recipe of experiments/slurm/ on a single-node Slurm the script starts; it
# starts daemons, so it runs alone, and only as root (skipped otherwise).
add_test(NAME slurm_array COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(slurm_array PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77 LABELS integration)
# The replay page in headless Chromium (Debian's chromium, from scripts/install-deps.sh);
# skipped, saying so, where it is not installed.
add_test(NAME browser_replay_page COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/view_test.sh $<TARGET_FILE:replan>
                                          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(browser_replay_page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
