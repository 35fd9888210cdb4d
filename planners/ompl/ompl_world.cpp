#include "planners/ompl/ompl_world.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/exact/segment_box.h"
#include "planners/core/sampling.h"

namespace replan::planners::ompl_bridge {

namespace ob = ompl::base;

namespace {

// The identity: a position is its own projection, in cells of a twentieth of the bounds,
// as OMPL's own identity projection would make them.
class PositionProjection final : public ob::ProjectionEvaluator {
 public:
  explicit PositionProjection(const ob::StateSpace* space) : ob::ProjectionEvaluator(space) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override {
    bounds_ = space_->as<ob::RealVectorStateSpace>()->getBounds();
    cellSizes_ = {(bounds_.high[0] - bounds_.low[0]) / 20, (bounds_.high[1] - bounds_.low[1]) / 20};
  }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const geometry::Point point = to_point(state);
    projection[0] = point.x;
    projection[1] = point.y;
  }
};

class PositionSpace final : public ob::RealVectorStateSpace {
 public:
  PositionSpace() : ob::RealVectorStateSpace(2) {}
  void registerProjections() override { registerDefaultProjection(std::make_shared<PositionProjection>(this)); }
};

}  // namespace

geometry::Point to_point(const ob::State* state) {
  const auto* position = state->as<ob::RealVectorStateSpace::StateType>();
  return {position->values[0], position->values[1]};
}

void set_point(ob::State* state, geometry::Point point) {
  auto* position = state->as<ob::RealVectorStateSpace::StateType>();
  position->values[0] = point.x;
  position->values[1] = point.y;
}

std::shared_ptr<ob::StateSpace> make_position_space(const geometry::Box& bounds) {
  auto space = std::make_shared<PositionSpace>();
  ob::RealVectorBounds limits(2);
  limits.setLow(0, bounds.min.x);
  limits.setHigh(0, bounds.max.x);
  limits.setLow(1, bounds.min.y);
  limits.setHigh(1, bounds.max.y);
  space->setBounds(limits);
  return space;
}

PointValidityChecker::PointValidityChecker(const ob::SpaceInformationPtr& space, std::shared_ptr<const WorldView> view)
    : ob::StateValidityChecker(space), view_(std::move(view)) {}

bool PointValidityChecker::isValid(const ob::State* state) const { return view_->known->is_free(to_point(state)); }

CertifiedMotionValidator::CertifiedMotionValidator(const ob::SpaceInformationPtr& space,
                                                   std::shared_ptr<const WorldView> view)
    : ob::MotionValidator(space), view_(std::move(view)) {}

bool CertifiedMotionValidator::checkMotion(const ob::State* from, const ob::State* to) const {
  const bool free = view_->known->is_free(geometry::Segment{to_point(from), to_point(to)});
  ++(free ? valid_ : invalid_);
  return free;
}

bool CertifiedMotionValidator::checkMotion(const ob::State* from, const ob::State* to,
                                           std::pair<ob::State*, double>& last_valid) const {
  const geometry::Segment motion{to_point(from), to_point(to)};
  const auto contact = view_->known->first_contact(motion);
  if (!contact) {
    ++valid_;
    return true;
  }
  ++invalid_;
  // The contact parameter is a rounded construction: step back from it until the exact
  // test certifies the piece, halving a few times before settling for `from` (valid, as
  // OMPL's contract requires of the motion's start).
  double parameter = contact->parameter * 0.999;
  geometry::Point last = motion.source;
  for (int attempt = 0; attempt < 4 && parameter > 0; ++attempt, parameter *= 0.5) {
    const geometry::Point candidate = geometry::point_at(motion, parameter);
    if (view_->known->is_free(geometry::Segment{motion.source, candidate})) {
      last = candidate;
      break;
    }
  }
  if (last == motion.source) parameter = 0;
  if (last_valid.first) set_point(last_valid.first, last);
  last_valid.second = parameter;
  return false;
}

StreamStateSampler::StreamStateSampler(const ob::StateSpace* space, std::shared_ptr<const WorldView> view,
                                       Random& random)
    : ob::StateSampler(space), view_(std::move(view)), random_(&random) {}

void StreamStateSampler::sampleUniform(ob::State* state) { set_point(state, sample_uniform(*view_->known, *random_)); }

void StreamStateSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  set_point(state, sample_near(to_point(near), distance, *view_->known, *random_));
}

void StreamStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double standard_deviation) {
  // Box-Muller from the stream's uniforms; 1 - u lies in (0, 1], so the logarithm is finite.
  const double radius = standard_deviation * std::sqrt(-2 * std::log(1 - random_->uniform01()));
  const double angle = 2 * std::numbers::pi * random_->uniform01();
  const geometry::Point centre = to_point(mean);
  const geometry::Box& bounds = view_->known->free_bounds();
  set_point(state, {std::clamp(centre.x + radius * std::cos(angle), bounds.min.x, bounds.max.x),
                    std::clamp(centre.y + radius * std::sin(angle), bounds.min.y, bounds.max.y)});
}

}  // namespace replan::planners::ompl_bridge
