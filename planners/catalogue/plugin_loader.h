// Loads planner plugins (plugin.h) and keeps the planners they register, which
// find_planner() and planner_names() offer after the catalogue's own.
#pragma once

#include <deque>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "planners/core/planner_description.h"

namespace replan::planners {

struct LoadedPlugin {
  std::filesystem::path file;  // absolute
  std::string content_hash;    // file_content_hash(file) when it was loaded
  std::vector<std::string> planners;
};

// Loads the plugin once (a file loaded before is not loaded again) and registers its
// planners. Throws std::runtime_error naming the file: it cannot be loaded (with the
// loader's reason), lacks an entry point, was built for another interface version (both
// named), or registers a bad planner or a name replan already knows.
const LoadedPlugin& load_plugin(const std::filesystem::path& file);

// Loads every *.so file of each folder of a colon-separated list, as $REPLAN_PLUGIN_PATH
// is written; empty entries and missing folders are skipped.
void load_plugins_on_path(std::string_view folders);

const std::deque<LoadedPlugin>& loaded_plugins();
// The plugin that registered the planner; nullptr for a planner of replan's own.
const LoadedPlugin* plugin_of(std::string_view planner);

// The planners plugins registered, in the order loaded.
const PlannerDescription* find_plugin_planner(std::string_view name);
std::vector<std::string> plugin_planner_names();

// "fnv1a64:" and 16 hexadecimal digits of the 64-bit FNV-1a hash of the file's bytes: a
// resumed experiment compares it to tell a rebuilt plugin.
std::string file_content_hash(const std::filesystem::path& file);

}  // namespace replan::planners
