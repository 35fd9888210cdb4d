# A planner plugin built outside replan's tree, against an installed replan only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build
#   PREFIX/bin/replan --plugin build/libstraight_line.so describe straight-line
cmake_minimum_required(VERSION 3.22)
project(straight_line LANGUAGES CXX)

find_package(replan CONFIG REQUIRED)

# MODULE: a library to be loaded, never linked. replan::plugin brings replan's headers and
# compile options; the `replan` program that loads the plugin provides replan's code.
add_library(straight_line MODULE straight_line.cpp)
target_compile_features(straight_line PRIVATE cxx_std_20)
target_link_libraries(straight_line PRIVATE replan::plugin)
# The library name `replan --plugin` and the experiment files expect.
set_target_properties(straight_line PROPERTIES PREFIX "lib" OUTPUT_NAME straight_line)
