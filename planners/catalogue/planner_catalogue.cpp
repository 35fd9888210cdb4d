#include "planners/catalogue/planner_catalogue.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

#include "planners/catalogue/plugin_loader.h"
#include "planners/drrt/drrt.h"
#include "planners/epn/epn.h"
#include "planners/lattice/dstar_lite.h"
#include "planners/lattice/potential_field.h"
#include "planners/mprrt/mprrt.h"
#include "planners/multistage/multistage.h"
#include "planners/multistage/rrt_epn.h"
#include "planners/ret/ret.h"
#include "planners/rrt/errt.h"
#include "planners/rrt/retraction_rrt.h"
#include "planners/rrt/rrt.h"
#include "planners/rrt/rrt_connect.h"
#include "planners/rrtx/rrtx.h"
#include "planners/rtrrtstar/rt_rrt_star.h"
#include "planners/safety/velocity_obstacle_planner.h"
#ifdef REPLAN_WITH_OMPL
#include "planners/ompl/ompl_planners.h"
#endif

namespace replan::planners {

const std::vector<PlannerDescription>& planner_catalogue() {
  static const std::vector<PlannerDescription> catalogue{
      rrt_connect_description(),
      rrt_description(),
      retraction_rrt_description(),
      errt_description(),
      drrt_adv_description(),
      drrt_noadv_description(),
      mprrt_adv_description(),
      mprrt_noadv_description(),
      ret_description(),
      epn_description(),
      rrtx_description(),
      rt_rrt_star_description(),
      dstar_lite_description(),
      potential_field_description(),
      rrt_epn_description(),
      multistage_description(),
  };
  return catalogue;
}

namespace {

// NAME+vo, built once per name on first use; descriptions are handed out by address.
const PlannerDescription& wrapped_in_velocity_obstacles(const PlannerDescription& wrapped) {
  static std::mutex guard;
  static std::map<std::string, PlannerDescription, std::less<>> built;
  const std::lock_guard lock(guard);
  auto found = built.find(wrapped.name);
  if (found == built.end()) found = built.emplace(wrapped.name, with_velocity_obstacles(wrapped)).first;
  return found->second;
}

}  // namespace

const PlannerDescription* find_planner(std::string_view name) {
  if (name.ends_with(velocity_obstacle_suffix)) {
    const PlannerDescription* wrapped = find_planner(name.substr(0, name.size() - velocity_obstacle_suffix.size()));
    return wrapped ? &wrapped_in_velocity_obstacles(*wrapped) : nullptr;
  }
  if (name.starts_with("ompl:")) {
#ifdef REPLAN_WITH_OMPL
    return &ompl_planner(name);
#else
    throw std::invalid_argument("planner '" + std::string(name) + "': replan was built without OMPL");
#endif
  }
  const auto& catalogue = planner_catalogue();
  const auto found = std::find_if(catalogue.begin(), catalogue.end(),
                                  [name](const PlannerDescription& planner) { return planner.name == name; });
  return found == catalogue.end() ? find_plugin_planner(name) : &*found;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const PlannerDescription& planner : planner_catalogue()) names.push_back(planner.name);
#ifdef REPLAN_WITH_OMPL
  for (std::string& name : ompl_planner_names()) names.push_back(std::move(name));
#endif
  for (std::string& name : plugin_planner_names()) names.push_back(std::move(name));
  return names;
}

}  // namespace replan::planners
