// RET's evolving population of sampling biases (Martin, Wright & Sheppard 2007; thesis
// §2.6, algorithm ExtendToTarget). An individual is one robot configuration that its tree
// is extended towards instead of a uniform sample. Each generation tries every individual
// once, in order, and gives it the fitness of what it grew; then the elite (the fittest
// fraction, 50% in the paper) survives unchanged and each other individual is replaced by
// a mutated copy of an elite, which samples the region around what grew well. An
// individual that scored 0 is neither kept nor copied: its place is drawn uniformly.
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/base/random.h"
#include "geometry/collision/collision_checker.h"

namespace replan::planners {

struct SamplingBias {
  geometry::Point configuration;
  double fitness = 0;  // of the individual's last try; 0 until tried
};

struct PopulationSettings {
  std::size_t size = 0;
  double elite_fraction = 0;  // at least one individual survives
  double mutation_scale = 0;  // map units: a copy moves uniformly by at most this on each axis
};

class BiasPopulation {
 public:
  // `settings.size` configurations uniform over the robot's free bounds.
  BiasPopulation(const PopulationSettings& settings, const geometry::CollisionChecker& known, Random& random);

  // The configuration of the next individual to try; once every individual of the
  // generation has been tried, the next generation is bred first.
  geometry::Point next(const geometry::CollisionChecker& known, Random& random);
  // The fitness of the individual next() returned last.
  void reward(double fitness);

  const std::vector<SamplingBias>& individuals() const { return individuals_; }
  std::size_t elite_count() const { return elite_count_; }
  // How many generations have been bred since the initial one.
  std::size_t generation() const { return generation_; }

 private:
  void breed(const geometry::CollisionChecker& known, Random& random);

  std::vector<SamplingBias> individuals_;
  std::size_t elite_count_;
  double mutation_scale_;
  std::size_t next_ = 0;  // the next individual to try this generation
  std::size_t generation_ = 0;
};

}  // namespace replan::planners
