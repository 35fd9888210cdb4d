#include "planners/ret/ret_population.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planners/core/sampling.h"

namespace replan::planners {
namespace {

std::size_t elite_count_of(const PopulationSettings& settings) {
  if (settings.size == 0) throw std::invalid_argument("BiasPopulation: the population is empty");
  const auto elite =
      static_cast<std::size_t>(std::lround(settings.elite_fraction * static_cast<double>(settings.size)));
  return std::clamp<std::size_t>(elite, 1, settings.size);
}

}  // namespace

BiasPopulation::BiasPopulation(const PopulationSettings& settings, const geometry::CollisionChecker& known,
                               Random& random)
    : elite_count_(elite_count_of(settings)), mutation_scale_(settings.mutation_scale) {
  individuals_.reserve(settings.size);
  for (std::size_t i = 0; i < settings.size; ++i) individuals_.push_back({sample_uniform(known, random)});
}

geometry::Point BiasPopulation::next(const geometry::CollisionChecker& known, Random& random) {
  if (next_ == individuals_.size()) breed(known, random);
  return individuals_[next_++].configuration;
}

void BiasPopulation::reward(double fitness) { individuals_[next_ - 1].fitness = fitness; }

void BiasPopulation::breed(const geometry::CollisionChecker& known, Random& random) {
  // Stable, so that equally fit individuals keep their order and runs repeat exactly.
  std::stable_sort(individuals_.begin(), individuals_.end(),
                   [](const SamplingBias& a, const SamplingBias& b) { return a.fitness > b.fitness; });
  const std::vector<SamplingBias> parents = individuals_;
  for (std::size_t i = 0; i < individuals_.size(); ++i) {
    const bool survives = i < elite_count_;
    const SamplingBias& parent = parents[survives ? i : (i - elite_count_) % elite_count_];
    // What grew nothing is worth neither keeping nor copying: its place is drawn afresh,
    // as the thesis's RandomState, which keeps exploring where every bias fails.
    if (parent.fitness <= 0) {
      individuals_[i] = {sample_uniform(known, random)};
    } else if (!survives) {
      individuals_[i] = {sample_near(parent.configuration, mutation_scale_, known, random)};
    }
  }
  next_ = 0;
  ++generation_;
}

}  // namespace replan::planners
