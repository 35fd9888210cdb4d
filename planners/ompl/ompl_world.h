// How an OMPL planner sees replan's world: 2D states are robot positions, validity is our
// counted point query, and certified motions are our exact segment query. The world a
// search asks about changes every tick (obstacles move), so every piece reads it through
// one shared view that the planner points at the current known world before it plans.
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>

#include <memory>

#include "geometry/base/random.h"
#include "geometry/collision/collision_checker.h"

namespace replan::planners::ompl_bridge {

struct WorldView {
  const geometry::CollisionChecker* known = nullptr;
};

geometry::Point to_point(const ompl::base::State* state);
void set_point(ompl::base::State* state, geometry::Point point);

// The robot's positions, inside `bounds`, with a default projection of their own: the one
// Debian's OMPL 1.5.2 registers for a 2D real vector space copies a byte count as a
// length and fails an Eigen assertion in every projection-based planner (KPIECE1, SBL,
// ProjEST, PDST).
std::shared_ptr<ompl::base::StateSpace> make_position_space(const geometry::Box& bounds);

// One counted point query per state.
class PointValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  PointValidityChecker(const ompl::base::SpaceInformationPtr& space, std::shared_ptr<const WorldView> view);
  bool isValid(const ompl::base::State* state) const override;

 private:
  std::shared_ptr<const WorldView> view_;
};

// One counted exact segment query per motion: a motion called valid is free.
class CertifiedMotionValidator final : public ompl::base::MotionValidator {
 public:
  CertifiedMotionValidator(const ompl::base::SpaceInformationPtr& space, std::shared_ptr<const WorldView> view);
  bool checkMotion(const ompl::base::State* from, const ompl::base::State* to) const override;
  // The last valid state is certified too: the segment from `from` to it is free.
  bool checkMotion(const ompl::base::State* from, const ompl::base::State* to,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  std::shared_ptr<const WorldView> view_;
};

// Samples from the planner's own replan stream (planners/sampling.h), so that a run is
// seeded like our planners' runs are, whichever motion validation is chosen.
class StreamStateSampler final : public ompl::base::StateSampler {
 public:
  StreamStateSampler(const ompl::base::StateSpace* space, std::shared_ptr<const WorldView> view, Random& random);
  void sampleUniform(ompl::base::State* state) override;
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double standard_deviation) override;

 private:
  std::shared_ptr<const WorldView> view_;
  Random* random_;
};

}  // namespace replan::planners::ompl_bridge
