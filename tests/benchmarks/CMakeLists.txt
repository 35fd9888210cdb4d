find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
# The speed race against OMPL's RRT-Connect needs OMPL.
if(NOT OMPL_FOUND)
  list(REMOVE_ITEM bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/ompl_race_bench.cpp)
endif()
add_executable(replan_bench ${bench_sources})
target_link_libraries(replan_bench PRIVATE replan_planners replan_geometry CGAL::CGAL benchmark::benchmark_main)
target_compile_definitions(replan_bench PRIVATE REPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
