# Layers: core (the interface, budget, path and the pieces several families share), the
# planner families on core, the combined planners on the families they combine, the safety
# layer that wraps any planner (on core), and the catalogue over them all.
set(here ${CMAKE_CURRENT_SOURCE_DIR})
replan_layer(replan_planners_core ${here}/core replan_geometry)
foreach(family rrt drrt mprrt ret epn lattice rrtx rtrrtstar)
  replan_layer(replan_planners_${family} ${here}/${family} replan_planners_core)
endforeach()
replan_layer(replan_planners_multistage ${here}/multistage replan_planners_epn)
replan_layer(replan_planners_safety ${here}/safety replan_planners_core)
replan_layer(replan_planners ${here}/catalogue replan_planners_rrt replan_planners_drrt replan_planners_mprrt
             replan_planners_ret replan_planners_multistage replan_planners_lattice replan_planners_rrtx
             replan_planners_rtrrtstar replan_planners_safety)
if(OMPL_FOUND)
  add_subdirectory(ompl)
  target_link_libraries(replan_planners PRIVATE replan_ompl)
  target_compile_definitions(replan_planners PUBLIC REPLAN_WITH_OMPL)
endif()

# What a planner plugin (catalogue/plugin.h) compiles with: replan's headers and compile
# options and CGAL's headers, but none of replan's libraries: the `replan` program that
# loads the plugin exports their code to it.
add_library(replan_plugin INTERFACE)
target_include_directories(replan_plugin INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                   $<INSTALL_INTERFACE:${REPLAN_INSTALL_INCLUDEDIR}>)
target_link_libraries(replan_plugin INTERFACE replan_options CGAL::CGAL)
