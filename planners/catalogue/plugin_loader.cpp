#include "planners/catalogue/plugin_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "geometry/base/fnv1a.h"
#include "planners/catalogue/planner_catalogue.h"
#include "planners/catalogue/plugin.h"

namespace replan::planners {
namespace {

namespace fs = std::filesystem;

// deque: find_planner hands out pointers into it, which later loads must not move.
std::deque<PlannerDescription>& registered_planners() {
  static std::deque<PlannerDescription> planners;
  return planners;
}

std::deque<LoadedPlugin>& plugins() {
  static std::deque<LoadedPlugin> loaded;
  return loaded;
}

class PluginLoad {
 public:
  explicit PluginLoad(fs::path file) : file_(std::move(file)) {}

  LoadedPlugin load() const {
    // Never closed: the planners' code and the descriptions' make functions live in it.
    void* handle = ::dlopen(file_.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) fail(std::string("cannot be loaded: ") + ::dlerror());
    const auto version = entry_point<int (*)()>(handle, "replan_plugin_interface_version");
    const int built_for = version();
    if (built_for != REPLAN_PLUGIN_INTERFACE_VERSION) {
      fail("built for plugin interface version " + std::to_string(built_for) + ", but this replan has version " +
           std::to_string(REPLAN_PLUGIN_INTERFACE_VERSION) + ": rebuild it against this replan");
    }
    const auto register_planners = entry_point<void (*)(PlannerRegistry&)>(handle, "replan_register_planners");
    PlannerRegistry registry;
    try {
      register_planners(registry);
    } catch (const std::exception& problem) {
      fail(problem.what());
    }
    if (registry.planners().empty()) fail("registers no planner");
    LoadedPlugin plugin{file_, file_content_hash(file_), {}};
    for (const PlannerDescription& planner : registry.planners()) {
      // The registry refused ompl: names, the only ones find_planner throws for.
      if (find_planner(planner.name)) fail("registers planner '" + planner.name + "', a name replan already has");
      plugin.planners.push_back(planner.name);
    }
    std::ranges::move(registry.planners(), std::back_inserter(registered_planners()));
    return plugin;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error("plugin " + file_.string() + ": " + problem);
  }

  template <typename Function>
  Function entry_point(void* handle, const char* name) const {
    void* symbol = ::dlsym(handle, name);
    if (!symbol) fail(std::string("has no entry point ") + name + " (see planners/catalogue/plugin.h)");
    return reinterpret_cast<Function>(symbol);
  }

  fs::path file_;
};

}  // namespace

const LoadedPlugin& load_plugin(const fs::path& file) {
  std::error_code missing;
  const fs::path absolute = fs::weakly_canonical(fs::absolute(file), missing);
  if (missing || !fs::is_regular_file(absolute)) {
    throw std::runtime_error("plugin " + file.string() + ": no such file");
  }
  for (const LoadedPlugin& plugin : plugins()) {
    if (plugin.file == absolute) return plugin;
  }
  return plugins().emplace_back(PluginLoad(absolute).load());
}

void load_plugins_on_path(std::string_view folders) {
  while (!folders.empty()) {
    const std::size_t colon = folders.find(':');
    const fs::path folder(folders.substr(0, colon));
    folders = colon == std::string_view::npos ? std::string_view{} : folders.substr(colon + 1);
    std::error_code unreadable;
    if (folder.empty() || !fs::is_directory(folder, unreadable)) continue;
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() == ".so" && entry.is_regular_file()) files.push_back(entry.path());
    }
    // Sorted, so that the planners are listed in the same order on every machine.
    std::ranges::sort(files);
    for (const fs::path& file : files) load_plugin(file);
  }
}

const std::deque<LoadedPlugin>& loaded_plugins() { return plugins(); }

const LoadedPlugin* plugin_of(std::string_view planner) {
  for (const LoadedPlugin& plugin : plugins()) {
    if (std::ranges::find(plugin.planners, planner) != plugin.planners.end()) return &plugin;
  }
  return nullptr;
}

const PlannerDescription* find_plugin_planner(std::string_view name) {
  const auto& planners = registered_planners();
  const auto found = std::ranges::find(planners, name, &PlannerDescription::name);
  return found == planners.end() ? nullptr : &*found;
}

std::vector<std::string> plugin_planner_names() {
  std::vector<std::string> names;
  for (const PlannerDescription& planner : registered_planners()) names.push_back(planner.name);
  return names;
}

std::string file_content_hash(const fs::path& file) {
  const std::optional<std::string> fingerprint = file_fingerprint(file);
  if (!fingerprint) throw std::runtime_error(file.string() + ": cannot be read");
  return *fingerprint;
}

}  // namespace replan::planners
