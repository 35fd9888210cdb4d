# Layers, lowest first: scenario (reading scenario files) <- sim (the closed loop of one run)
# <- runner (experiments of many runs in child processes) <- report (statistics, tables,
# figures, the paper) <- cli (the `replan` command line).
set(here ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
# toml++ reads scenario files, experiment files and manifests; it stays behind their .cpp files.
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)

replan_layer(replan_scenario ${here}/scenario replan_planners)
target_link_libraries(replan_scenario PRIVATE PkgConfig::TOMLPLUSPLUS)
replan_layer(replan_sim ${here}/sim replan_scenario)
target_link_libraries(replan_sim PRIVATE nlohmann_json::nlohmann_json)
replan_layer(replan_runner ${here}/runner replan_sim Threads::Threads)
target_link_libraries(replan_runner PRIVATE PkgConfig::TOMLPLUSPLUS)
replan_layer(replan_report ${here}/report replan_runner)

# The program version an output folder's manifest records and --version prints: `git
# describe --always --dirty` at every build, not only when CMake configures, so an edit
# after the last commit is seen as -dirty.
find_package(Git QUIET)
set(version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/experiments/program_version.h)
add_custom_target(replan_program_version
                  COMMAND ${CMAKE_COMMAND} -DGIT_EXECUTABLE=${GIT_EXECUTABLE} -DSOURCE=${PROJECT_SOURCE_DIR}
                          -DOUTPUT=${version_header} -P ${here}/runner/program_version.cmake
                  BYPRODUCTS ${version_header} VERBATIM)
add_dependencies(replan_runner replan_program_version)
target_include_directories(replan_runner PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The commands, a library so that the tests can call them; main.cpp is the program.
file(GLOB cli_sources CONFIGURE_DEPENDS ${here}/cli/*.cpp)
list(REMOVE_ITEM cli_sources ${here}/cli/main.cpp)
add_library(replan_cli STATIC ${cli_sources})
target_include_directories(replan_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(replan_cli PUBLIC replan_report)

# Everything above geometry and planners, for the tests and benchmarks.
add_library(replan_experiments INTERFACE)
target_link_libraries(replan_experiments INTERFACE replan_cli)

add_executable(replan ${here}/cli/main.cpp)
target_link_libraries(replan PRIVATE replan_cli CLI11::CLI11)
# `replan report` puts the thesis's published numbers beside ours.
target_compile_definitions(replan PRIVATE REPLAN_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/data/reference")
# `replan figures`, `paper` and `reproduce` use the gnuplot scripts, the paper's sources
# and the bundled experiment files of the source tree.
target_compile_definitions(replan PRIVATE REPLAN_PLOTS_DIR="${here}/report/plots"
                                          REPLAN_PAPER_DIR="${PROJECT_SOURCE_DIR}/paper"
                                          REPLAN_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/data/experiments")
