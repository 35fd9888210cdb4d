#include "planners/epn/epn_obstacle_boxes.h"

#include <algorithm>

namespace replan::planners {
namespace {

// A table by id is kept while the largest id is at most this many times the count of
// obstacles (plus a little for small worlds): a map's ids number its obstacles.
constexpr std::size_t sparsest_ids = 4;
constexpr std::size_t few_obstacles = 64;

}  // namespace

void EpnObstacleBoxes::file(const geometry::CollisionChecker& known) {
  known_ = &known;
  by_id_.clear();
  const auto& statics = known.static_obstacles().boxes();
  const auto& movings = known.moving_obstacles().boxes();
  geometry::ObstacleId largest = 0;
  for (const geometry::IndexedBox& box : statics) largest = std::max(largest, box.id);
  for (const geometry::IndexedBox& box : movings) largest = std::max(largest, box.id);
  if (largest >= sparsest_ids * (statics.size() + movings.size()) + few_obstacles) return;
  by_id_.resize(static_cast<std::size_t>(largest) + 1);
  for (std::size_t slot = 0; slot < statics.size(); ++slot) add(statics[slot].id, slot, Kind::static_obstacle);
  for (std::size_t slot = 0; slot < movings.size(); ++slot) add(movings[slot].id, slot, Kind::moving);
}

void EpnObstacleBoxes::add(geometry::ObstacleId id, std::size_t slot, Kind kind) {
  Entry& entry = by_id_[id];
  entry = entry.kind == Kind::none ? Entry{static_cast<std::uint32_t>(slot), kind} : Entry{0, Kind::several};
}

std::optional<FiledBox> EpnObstacleBoxes::find(geometry::ObstacleId id) const {
  if (id >= by_id_.size()) return std::nullopt;
  const Entry& entry = by_id_[id];
  switch (entry.kind) {
    case Kind::static_obstacle:
      return FiledBox{known_->static_obstacles().boxes()[entry.slot].box, true};
    case Kind::moving:
      return FiledBox{known_->moving_obstacles().boxes()[entry.slot].box, false};
    case Kind::none:
    case Kind::several:
      break;
  }
  return std::nullopt;
}

}  // namespace replan::planners
