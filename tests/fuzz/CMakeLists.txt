# One libFuzzer executable per reader, `<target>_fuzz` from `<target>_fuzz.cpp`; scripts/fuzz.sh
# builds them (target replan_fuzzers) and runs each over its corpus/<target>/ seeds.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "REPLAN_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

# Coverage hooks in every replan library, where the readers are: without them libFuzzer sees
# only the harness and mutates blind. The libraries we use stay uninstrumented, except the
# header-only ones (toml++) compiled into our files.
target_compile_options(replan_options INTERFACE $<BUILD_INTERFACE:-fsanitize=fuzzer-no-link>)

add_library(replan_fuzz_support STATIC fuzz_files.cpp)
target_link_libraries(replan_fuzz_support PUBLIC replan_options)

add_custom_target(replan_fuzzers)
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(target ${source} NAME_WE)
  add_executable(${target} ${source})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  # libFuzzer's main and runtime: on the executables only.
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE replan_fuzz_support replan_cli)
  add_dependencies(replan_fuzzers ${target})
endforeach()
