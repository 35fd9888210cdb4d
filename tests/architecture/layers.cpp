#include "architecture/layers.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace replan::test_support {

const std::vector<Layer>& layers() {
  static const std::vector<Layer> all = [] {
    const std::vector<std::string> geometry = {"geometry/base", "geometry/exact", "geometry/nearest", "geometry/maps",
                                               "geometry/collision"};
    const std::vector<std::string> families = {"planners/rrt",  "planners/drrt",     "planners/mprrt",
                                               "planners/ret",  "planners/epn",      "planners/lattice",
                                               "planners/rrtx", "planners/rtrrtstar"};
    const auto with = [](std::vector<std::string> below, const std::vector<std::string>& more) {
      below.insert(below.end(), more.begin(), more.end());
      return below;
    };
    const auto planners_core = with(geometry, {"planners/core"});
    const auto all_planners = with(with(planners_core, families),
                                   {"planners/multistage", "planners/ompl", "planners/safety", "planners/catalogue"});
    std::vector<Layer> table = {
        {"geometry/base", {}},
        {"geometry/exact", {"geometry/base"}},
        {"geometry/nearest", {"geometry/base", "geometry/exact"}},
        {"geometry/maps", {"geometry/base", "geometry/exact"}},
        {"geometry/collision", {"geometry/base", "geometry/exact", "geometry/maps"}},
        {"planners/core", geometry},
    };
    for (const std::string& family : families) table.push_back({family, planners_core});
    table.push_back({"planners/multistage", with(planners_core, {"planners/epn"})});
    table.push_back({"planners/ompl", planners_core});
    table.push_back({"planners/safety", planners_core});
    table.push_back({"planners/catalogue", all_planners});
    table.push_back({"experiments/scenario", all_planners});
    table.push_back({"experiments/sim", with(all_planners, {"experiments/scenario"})});
    table.push_back({"experiments/runner", with(all_planners, {"experiments/scenario", "experiments/sim"})});
    table.push_back(
        {"experiments/report", with(all_planners, {"experiments/scenario", "experiments/sim", "experiments/runner"})});
    table.push_back({"experiments/cli", with(all_planners, {"experiments/scenario", "experiments/sim",
                                                            "experiments/runner", "experiments/report"})});
    return table;
  }();
  return all;
}

namespace {

std::string folder_of(const std::string& path) { return std::filesystem::path(path).parent_path().generic_string(); }

const Layer* layer_of(const std::string& folder) {
  const auto& all = layers();
  const auto found = std::find_if(all.begin(), all.end(), [&](const Layer& layer) { return layer.folder == folder; });
  return found == all.end() ? nullptr : &*found;
}

// Our own includes name a folder of the tree; system and library headers do not.
bool is_ours(const std::string& folder) {
  return folder.starts_with("geometry/") || folder.starts_with("planners/") || folder.starts_with("experiments/");
}

}  // namespace

std::vector<LayerViolation> layer_violations(const std::string& file, std::string_view text) {
  const Layer* layer = layer_of(folder_of(file));
  if (!layer) return {{file, 0, "(the file's folder is no declared layer)"}};
  static const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<LayerViolation> violations;
  std::istringstream lines{std::string(text)};
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    std::smatch match;
    if (!std::regex_search(line, match, include)) continue;
    const std::string included = match[1];
    const std::string folder = folder_of(included);
    // The generated header of the build (experiments/program_version.h) sits in no layer.
    if (!is_ours(folder) || folder == "experiments") continue;
    const bool allowed = folder == layer->folder ||
                         std::find(layer->includes.begin(), layer->includes.end(), folder) != layer->includes.end();
    if (!allowed) violations.push_back({file, number, included});
  }
  return violations;
}

}  // namespace replan::test_support
