// A plugin built for an interface version this replan does not have: replan must refuse
// to load it, naming the file and both versions, and call none of its code.
#include <cstdlib>

#include "planners/catalogue/plugin.h"

extern "C" int replan_plugin_interface_version() { return REPLAN_PLUGIN_INTERFACE_VERSION + 1; }

extern "C" void replan_register_planners(replan::planners::PlannerRegistry&) { std::abort(); }
