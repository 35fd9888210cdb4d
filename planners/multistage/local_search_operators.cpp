#include "planners/multistage/local_search_operators.h"

#include <stdexcept>

namespace replan::planners {

bool try_arc(std::vector<geometry::Point>& waypoints, std::size_t segment, double vicinity,
             const geometry::CollisionChecker& known, Random& random, geometry::ObstacleScope scope) {
  if (segment + 1 >= waypoints.size()) throw std::invalid_argument("try_arc: the segment is not in the path");
  const double offset = random.uniform(-vicinity, vicinity);
  const geometry::Point point1 = waypoints[segment];
  const geometry::Point point2 = waypoints[segment + 1];
  geometry::Point new1 = point1;
  geometry::Point new2 = point2;
  if (random.below(2) == 1) {
    new1.x += offset;
    new2.x += offset;
  } else {
    new1.y += offset;
    new2.y += offset;
  }
  if (!known.is_free(geometry::Segment{point1, new1}, scope) || !known.is_free(geometry::Segment{new1, new2}, scope) ||
      !known.is_free(geometry::Segment{new2, point2}, scope)) {
    return false;
  }
  const auto after_point1 = waypoints.begin() + static_cast<std::ptrdiff_t>(segment + 1);
  waypoints.insert(after_point1, {new1, new2});
  return true;
}

bool try_mutation(std::vector<geometry::Point>& waypoints, std::size_t point, double vicinity,
                  const geometry::CollisionChecker& known, Random& random, geometry::ObstacleScope scope) {
  if (point == 0 || point + 1 >= waypoints.size()) {
    throw std::invalid_argument("try_mutation: only an inner waypoint may move");
  }
  geometry::Point moved = waypoints[point];
  moved.x += random.uniform(-vicinity, vicinity);
  moved.y += random.uniform(-vicinity, vicinity);
  if (!known.is_free(geometry::Segment{waypoints[point - 1], moved}, scope) ||
      !known.is_free(geometry::Segment{moved, waypoints[point + 1]}, scope)) {
    return false;
  }
  waypoints[point] = moved;
  return true;
}

}  // namespace replan::planners
