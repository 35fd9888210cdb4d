#include "planners/core/post_process.h"

namespace replan::planners {

Path post_process(const Path& path, const geometry::CollisionChecker& known, geometry::ObstacleScope scope) {
  std::vector<geometry::Point> points = path.waypoints();
  std::size_t i = 0;
  while (i + 2 < points.size()) {
    if (known.is_free(geometry::Segment{points[i], points[i + 2]}, scope)) {
      points.erase(points.begin() + static_cast<std::ptrdiff_t>(i + 1));
    } else {
      ++i;
    }
  }
  return Path(std::move(points));
}

}  // namespace replan::planners
