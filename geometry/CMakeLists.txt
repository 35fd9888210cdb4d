# Layers, lowest first: base (what every layer shares), exact (primitives and certified
# predicates), nearest and maps on exact, collision on maps.
set(here ${CMAKE_CURRENT_SOURCE_DIR})
replan_layer(replan_base ${here}/base)
replan_layer(replan_geometry_exact ${here}/exact replan_base)
target_link_libraries(replan_geometry_exact PRIVATE CGAL::CGAL)
replan_layer(replan_geometry_nearest ${here}/nearest replan_geometry_exact)
target_link_libraries(replan_geometry_nearest PRIVATE CGAL::CGAL)
replan_layer(replan_geometry_maps ${here}/maps replan_geometry_exact)
replan_layer(replan_geometry_collision ${here}/collision replan_geometry_maps)
target_link_libraries(replan_geometry_collision PRIVATE CGAL::CGAL)

# The whole geometry layer, for what sits above it.
add_library(replan_geometry INTERFACE)
target_link_libraries(replan_geometry INTERFACE replan_geometry_nearest replan_geometry_collision)
