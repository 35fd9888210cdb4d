// The entry points of a planner plugin: a shared library, built outside the tree against
// an installed replan, that adds planners to the catalogue. It defines both functions,
//
//   extern "C" int replan_plugin_interface_version() { return REPLAN_PLUGIN_INTERFACE_VERSION; }
//   extern "C" void replan_register_planners(replan::planners::PlannerRegistry& registry) {
//     registry.add(my_planner_description());
//   }
//
// and is loaded with `replan --plugin FILE` or from a folder of $REPLAN_PLUGIN_PATH. Its
// code calls replan's own, which the `replan` program exports: the plugin links none of
// replan's libraries (CMake: target_link_libraries(PLUGIN PRIVATE replan::plugin)).
#pragma once

#include "planners/catalogue/planner_registry.h"

// Raised whenever a header a plugin compiles against changes what crosses the boundary
// (PlannerDescription, PlannerSetup, Planner, PlanningContext, the registry); a plugin
// that reports another number is refused.
#define REPLAN_PLUGIN_INTERFACE_VERSION 2

extern "C" {
// The REPLAN_PLUGIN_INTERFACE_VERSION the plugin was compiled with.
int replan_plugin_interface_version();
// Adds the plugin's planners; called once, after the version matched.
void replan_register_planners(replan::planners::PlannerRegistry& registry);
}
