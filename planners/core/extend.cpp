#include "planners/core/extend.h"

namespace replan::planners {

Extension extend(RrtTree& tree, geometry::Point target, const geometry::CollisionChecker& known,
                 geometry::ObstacleScope scope) {
  const std::size_t near = tree.nearest(target);
  const geometry::Point from = tree.point(near);
  if (from == target) return {ExtendResult::reached, near};
  const auto contact = known.first_contact({from, target}, scope);
  if (!contact) return {ExtendResult::reached, tree.add(target, near)};
  const geometry::Point midpoint{from.x + (contact->point.x - from.x) / 2, from.y + (contact->point.y - from.y) / 2};
  if (midpoint == from || !known.is_free(geometry::Segment{from, midpoint}, scope)) return {};
  return {ExtendResult::advanced, tree.add(midpoint, near)};
}

}  // namespace replan::planners
