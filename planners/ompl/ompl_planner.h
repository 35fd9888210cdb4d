// An OMPL geometric planner in replan's closed loop (Sucan, Moll & Kavraki, "The Open
// Motion Planning Library", IEEE RAM 2012): like the iterated-RRT baseline it keeps its
// path while the path is free and, once it is blocked, searches again from scratch, the
// robot waiting while it searches. A search may span several ticks; its tree stays, and
// the path it finds is checked against what is known then before the robot follows it,
// by the motion validation the planner was given (OMPL's own, in ompl-default mode: the
// robot then follows what a user of OMPL would get, contacts included).
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "planners/core/planner.h"
#include "planners/ompl/ompl_world.h"

namespace replan::planners::ompl_bridge {

struct OmplPlannerType {
  std::string name;  // OMPL's class name: ompl:<name>
  ompl::base::PlannerPtr (*make)(const ompl::base::SpaceInformationPtr& space);
  // Gives the planner counting indices (CountingGnat), once it has its problem (some
  // planners' setup needs it); nullptr for planners that keep their index to themselves.
  void (*count_lookups)(ompl::base::Planner& planner);
};

enum class MotionValidation {
  certified,     // CertifiedMotionValidator: our exact segment query
  ompl_default,  // OMPL's DiscreteMotionValidator at its default resolution, on our point query
};

struct OmplSettings {
  MotionValidation motion_validation = MotionValidation::certified;
  // OMPL parameters (ParamSet names) to set, as OMPL parses them; the rest keep OMPL's.
  std::vector<std::pair<std::string, std::string>> parameters;
};

class OmplPlanner final : public Planner {
 public:
  OmplPlanner(const OmplPlannerType& type, OmplSettings settings, PlannerSetup setup);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

 private:
  void start_search(const PlanningContext& context);
  ompl::base::SpaceInformationPtr make_space_information(const geometry::CollisionChecker& known);
  std::vector<geometry::Point> solution(const PlanningContext& context) const;
  // By the chosen motion validation: the exact segment query, or OMPL's validator.
  bool is_valid(const Path& path) const;

  const OmplPlannerType* type_;
  OmplSettings settings_;
  PlannerSetup setup_;
  std::shared_ptr<WorldView> view_ = std::make_shared<WorldView>();
  ompl::base::SpaceInformationPtr space_;
  ompl::base::PlannerPtr search_;
};

}  // namespace replan::planners::ompl_bridge
