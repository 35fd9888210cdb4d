file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(replan_tests main.cpp ${test_sources} ${support_sources})
target_include_directories(replan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(replan_tests PRIVATE replan_experiments replan_planners replan_geometry
                                           CGAL::CGAL PkgConfig::GMPXX Catch2::Catch2)
target_compile_definitions(replan_tests PRIVATE REPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(REPLAN_SANITIZE)
  target_compile_definitions(replan_tests PRIVATE REPLAN_SANITIZED_TESTS)
endif()

include(Catch)
catch_discover_tests(replan_tests)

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
add_test(NAME cli_list_planners COMMAND replan list-planners)
set_tests_properties(cli_list_planners PROPERTIES PASS_REGULAR_EXPRESSION "rrt-connect")
add_test(NAME cli_run_prints_a_record COMMAND replan run data/scenarios/static-map1.toml --planner rrt-connect
         --run 1 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_run_prints_a_record PROPERTIES PASS_REGULAR_EXPRESSION "\"success\": true")
