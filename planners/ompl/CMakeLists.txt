# The ompl:<Name> planners, compiled into replan_planners when OMPL is found.
file(GLOB ompl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(replan_ompl OBJECT ${ompl_sources})
target_include_directories(replan_ompl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(replan_ompl PUBLIC replan_geometry replan_ompl_dependency)
