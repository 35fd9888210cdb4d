cmake_minimum_required(VERSION 3.22)
project(replan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(REPLAN_WERROR "Treat warnings in replan's own code as errors" OFF)
option(REPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REPLAN_BENCHMARKS "Build the Google Benchmark programs" ON)
# libFuzzer targets for every reader (tests/fuzz, scripts/fuzz.sh); needs clang.
option(REPLAN_FUZZ "Build the libFuzzer targets beside the tests" OFF)

find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Catch2 2.13 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)

# OMPL is optional: when found, its geometric planners run in replan as ompl:<Name>.
option(REPLAN_WITH_OMPL "Build the ompl:<Name> planners when OMPL is found" ON)
if(REPLAN_WITH_OMPL)
  find_package(ompl QUIET)
endif()
if(OMPL_FOUND)
  message(STATUS "replan: OMPL ${OMPL_VERSION} found, building the ompl:<Name> planners")
  add_library(replan_ompl_dependency INTERFACE)
  # SYSTEM: OMPL's headers warn under our flags, which must stay -Werror clean.
  target_include_directories(replan_ompl_dependency SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  # libompl alone: OMPL's config also lists Boost's and ODE's development libraries, which
  # Debian's libompl-dev does not need (libompl.so names its own dependencies).
  find_library(REPLAN_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)
  target_link_libraries(replan_ompl_dependency INTERFACE ${REPLAN_OMPL_LIBRARY})
else()
  message(STATUS "replan: building without OMPL (not found, or REPLAN_WITH_OMPL=OFF): no ompl:<Name> planners")
endif()

# Warnings and sanitizers apply to our targets only, never to the libraries we use.
# BUILD_INTERFACE: an installed replan passes its users -frounding-math, not our warnings.
add_library(replan_options INTERFACE)
target_compile_options(replan_options INTERFACE $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic>)
if(REPLAN_WERROR)
  target_compile_options(replan_options INTERFACE $<BUILD_INTERFACE:-Werror>)
endif()
# GCC 12 warns falsely about std::string concatenation at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(replan_options INTERFACE $<BUILD_INTERFACE:-Wno-restrict>)
endif()
if(REPLAN_SANITIZE)
  target_compile_options(replan_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                  -fno-omit-frame-pointer)
  # GCC's sanitizer instrumentation makes -Wmaybe-uninitialized report false positives
  # (in libstdc++'s std::function, through Catch2), as GCC's manual warns.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(replan_options INTERFACE -Wno-maybe-uninitialized)
  endif()
  # Clang also checks pointer arithmetic on null, which Boost.Container's deque does when it
  # clears an empty deque (inside CGAL's kd-tree); the list exempts that header alone.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(replan_options
                           INTERFACE -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/sanitizer-ignorelist.txt)
  endif()
  target_link_options(replan_options INTERFACE -fsanitize=address,undefined)
endif()
# CGAL's interval filter needs the FPU rounding mode it sets; keep the compiler from folding it away.
target_compile_options(replan_options INTERFACE -frounding-math)

include(GNUInstallDirs)
# Installed headers keep their folders under include/replan, so that
# #include "planners/core/planner.h" reads the same inside the tree and out of it.
set(REPLAN_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/replan)

# One static library per layer folder, linking only the layers below it; the include check
# in tests/ (layering_test.cpp) keeps the sources to the same order.
function(replan_layer target folder)
  file(GLOB layer_sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  add_library(${target} STATIC ${layer_sources})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${REPLAN_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC replan_options ${ARGN})
  set_property(GLOBAL APPEND PROPERTY REPLAN_LAYERS ${target})
endfunction()

add_subdirectory(geometry)
add_subdirectory(planners)
add_subdirectory(experiments)
add_subdirectory(paper)

# `cmake --install`: the program, the libraries, their headers, the data the program reads
# (experiments/cli/data_paths.h) and the CMake package find_package(replan) reads.
include(CMakePackageConfigHelpers)
get_property(replan_layers GLOBAL PROPERTY REPLAN_LAYERS)
set(replan_exported replan_options replan_geometry replan_cli replan_experiments replan_plugin ${replan_layers})
if(OMPL_FOUND)
  list(APPEND replan_exported replan_ompl_dependency)
endif()
foreach(target ${replan_exported})
  string(REGEX REPLACE "^replan_" "" exported_name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${exported_name})
endforeach()
install(TARGETS replan ${replan_exported} EXPORT replanTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(folder geometry planners experiments)
  install(DIRECTORY ${folder}/ DESTINATION ${REPLAN_INSTALL_INCLUDEDIR}/${folder}
          FILES_MATCHING PATTERN "*.h" PATTERN "examples" EXCLUDE)
endforeach()
set(REPLAN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/replan)
install(DIRECTORY data DESTINATION ${REPLAN_INSTALL_DATADIR})
install(DIRECTORY experiments/report/plots DESTINATION ${REPLAN_INSTALL_DATADIR}/experiments/report)
install(DIRECTORY paper DESTINATION ${REPLAN_INSTALL_DATADIR} PATTERN "CMakeLists.txt" EXCLUDE)
set(REPLAN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/replan)
install(EXPORT replanTargets NAMESPACE replan:: DESTINATION ${REPLAN_INSTALL_CMAKEDIR})
configure_package_config_file(experiments/replanConfig.cmake.in ${PROJECT_BINARY_DIR}/replanConfig.cmake
                              INSTALL_DESTINATION ${REPLAN_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/replanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/replanConfig.cmake ${PROJECT_BINARY_DIR}/replanConfigVersion.cmake
        DESTINATION ${REPLAN_INSTALL_CMAKEDIR})

enable_testing()
add_subdirectory(tests)
if(REPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
