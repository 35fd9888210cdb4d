#include "planners/ompl/ompl_planner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include <stdexcept>

#include "planners/ompl/counting_nearest_neighbors.h"

namespace replan::planners::ompl_bridge {

namespace ob = ompl::base;

OmplPlanner::OmplPlanner(const OmplPlannerType& type, OmplSettings settings, PlannerSetup setup)
    : type_(&type), settings_(std::move(settings)), setup_(std::move(setup)) {}

void OmplPlanner::plan(const PlanningContext& context, const Budget& budget) {
  view_->known = &context.known;
  if (!path_.empty()) {
    if (is_valid(path_)) return;
    path_.clear();
  }
  if (!search_) start_search(context);
  const ob::PlannerTerminationCondition termination([&budget] { return budget.exhausted(); });
  const ob::PlannerStatus status = search_->solve(termination);
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    Path found(solution(context));
    search_.reset();
    if (is_valid(found)) path_ = std::move(found);
    return;
  }
  // A planner that stops before its budget does (a roadmap without a solution, a start
  // inside a moving obstacle) has given up on this search: the next tick starts afresh.
  if (!budget.exhausted()) search_.reset();
}

void OmplPlanner::start_search(const PlanningContext& context) {
  if (!space_) space_ = make_space_information(context.known);
  search_ = type_->make(space_);
  ob::ScopedState<> start(space_), goal(space_);
  set_point(start.get(), context.robot);
  set_point(goal.get(), context.goal);
  auto problem = std::make_shared<ob::ProblemDefinition>(space_);
  problem->setStartAndGoalStates(start, goal);
  search_->setProblemDefinition(problem);
  if (type_->count_lookups) {
    const LookupCounterSlot slot(setup_.lookups);
    type_->count_lookups(*search_);
  }
  // After the index: a new index resets what some parameters configured (PRM's neighbours).
  for (const auto& [name, value] : settings_.parameters) {
    if (!search_->params().setParam(name, value)) {
      throw std::invalid_argument("ompl:" + type_->name + " refused " + name + " = " + value);
    }
  }
  ++restarts_;
}

ob::SpaceInformationPtr OmplPlanner::make_space_information(const geometry::CollisionChecker& known) {
  const auto positions = make_position_space(known.free_bounds());
  positions->setStateSamplerAllocator(
      [view = std::shared_ptr<const WorldView>(view_), random = &setup_.random](const ob::StateSpace* space) {
        return std::make_shared<StreamStateSampler>(space, view, *random);
      });
  auto space = std::make_shared<ob::SpaceInformation>(positions);
  space->setStateValidityChecker(std::make_shared<PointValidityChecker>(space, view_));
  if (settings_.motion_validation == MotionValidation::certified) {
    space->setMotionValidator(std::make_shared<CertifiedMotionValidator>(space, view_));
  }
  space->setup();
  return space;
}

bool OmplPlanner::is_valid(const Path& path) const {
  if (settings_.motion_validation == MotionValidation::certified) return path.is_free(*view_->known);
  // As OMPL would judge it: a user of OMPL's defaults gets the paths its validator accepts.
  ob::ScopedState<> from(space_), to(space_);
  const auto& waypoints = path.waypoints();
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    set_point(from.get(), waypoints[i - 1]);
    set_point(to.get(), waypoints[i]);
    if (!space_->checkMotion(from.get(), to.get())) return false;
  }
  return true;
}

std::vector<geometry::Point> OmplPlanner::solution(const PlanningContext& context) const {
  auto& path = static_cast<ompl::geometric::PathGeometric&>(*search_->getProblemDefinition()->getSolutionPath());
  std::vector<geometry::Point> waypoints;
  for (const ob::State* state : path.getStates()) waypoints.push_back(to_point(state));
  // Goals are reached within OMPL's threshold; the robot drives to the goal itself.
  if (waypoints.empty() || waypoints.front() != context.robot) waypoints.insert(waypoints.begin(), context.robot);
  if (waypoints.back() != context.goal) waypoints.push_back(context.goal);
  return waypoints;
}

void OmplPlanner::append_tree_edges(std::vector<geometry::Segment>& out) const {
  if (!search_) return;
  ob::PlannerData data(space_);
  search_->getPlannerData(data);
  std::vector<unsigned int> targets;
  for (unsigned int vertex = 0; vertex < data.numVertices(); ++vertex) {
    data.getEdges(vertex, targets);
    for (const unsigned int target : targets) {
      out.push_back({to_point(data.getVertex(vertex).getState()), to_point(data.getVertex(target).getState())});
    }
  }
}

}  // namespace replan::planners::ompl_bridge
