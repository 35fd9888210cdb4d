# The ompl:<Name> planners, linked into the catalogue when OMPL is found.
replan_layer(replan_ompl ${CMAKE_CURRENT_SOURCE_DIR} replan_planners_core replan_ompl_dependency)
