#include "planners/core/sampling.h"

#include <algorithm>

namespace replan::planners {

geometry::Point sample_uniform(const geometry::CollisionChecker& known, Random& random) {
  const geometry::Box& bounds = known.free_bounds();
  return {random.uniform(bounds.min.x, bounds.max.x), random.uniform(bounds.min.y, bounds.max.y)};
}

geometry::Point sample_near(geometry::Point centre, double radius, const geometry::CollisionChecker& known,
                            Random& random) {
  const geometry::Box& bounds = known.free_bounds();
  const double min_x = std::max(bounds.min.x, centre.x - radius);
  const double max_x = std::min(bounds.max.x, centre.x + radius);
  const double min_y = std::max(bounds.min.y, centre.y - radius);
  const double max_y = std::min(bounds.max.y, centre.y + radius);
  if (min_x >= max_x || min_y >= max_y) return sample_uniform(known, random);
  return {random.uniform(min_x, max_x), random.uniform(min_y, max_y)};
}

}  // namespace replan::planners
