#include "planners/rrt/retraction_rrt.h"

#include <algorithm>
#include <optional>

#include "planners/rrt/retraction.h"
#include "planners/rrt/rrt_parameters.h"

namespace replan::planners {
namespace {

// The inflated box of a known obstacle; nullopt for the map's boundary.
std::optional<geometry::Box> obstacle_box(const geometry::CollisionChecker& known, geometry::ObstacleId id) {
  const auto with_id = [id](const geometry::IndexedBox& box) { return box.id == id; };
  const auto& statics = known.static_obstacles().boxes();
  if (const auto found = std::find_if(statics.begin(), statics.end(), with_id); found != statics.end()) {
    return found->box;
  }
  const auto& moving = known.moving_obstacles().boxes();
  if (const auto found = std::find_if(moving.begin(), moving.end(), with_id); found != moving.end()) {
    return found->box;
  }
  return std::nullopt;
}

}  // namespace

RetractionRrt::RetractionRrt(PlannerSetup setup, const GoalBiasedParameters& parameters)
    : SingleTreeReplanner(std::move(setup), parameters, parameters.post_process), goal_bias_(parameters.goal_bias) {}

void RetractionRrt::grow(SingleTreeRrt& tree, const PlanningContext& context) {
  const geometry::Point sample = goal_biased_sample(context, goal_bias_);
  const SingleTreeRrt::Extension extension = tree.step_towards(sample, context.known);
  if (!extension.contact) return;
  const std::optional<geometry::Box> box = obstacle_box(context.known, extension.contact->obstacle);
  const std::vector<geometry::Point> retraction =
      box ? retraction_path(*box, extension.contact->point, sample, context.known.free_bounds())
          : std::vector<geometry::Point>{};
  if (retraction.empty()) {
    tree.settle_blocked(extension, context.known);
    return;
  }
  for (const geometry::Point point : retraction) {
    tree.extend(point, context.known);
    if (tree.reached_goal()) return;
  }
}

PlannerDescription retraction_rrt_description() {
  return {"rrrt",
          "Zhang and Manocha's retraction-based RRT: as rrt, but a blocked extension is retracted round the obstacle "
          "it met, towards the boundary point closest to the sample",
          goal_biased_parameter_table().declarations(), planner_factory<RetractionRrt>(goal_biased_parameter_table())};
}

}  // namespace replan::planners
