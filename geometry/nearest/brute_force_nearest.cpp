#include "geometry/nearest/brute_force_nearest.h"

#include <stdexcept>

namespace replan::geometry {

void BruteForceNearest::insert(std::size_t id, Point point) {
  if (!slot_by_id_.try_emplace(id, points_.size()).second) {
    throw std::invalid_argument("BruteForceNearest::insert: id already present");
  }
  points_.push_back(id, point);
}

void BruteForceNearest::remove(std::size_t id) {
  const auto found = slot_by_id_.find(id);
  if (found == slot_by_id_.end()) {
    throw std::invalid_argument("BruteForceNearest::remove: id not present");
  }
  const std::size_t slot = found->second;
  slot_by_id_.erase(found);
  if (slot + 1 != points_.size()) slot_by_id_[points_.id(points_.size() - 1)] = slot;
  points_.swap_remove(slot);
}

void BruteForceNearest::clear() {
  points_.clear();
  slot_by_id_.clear();
}

std::optional<std::size_t> BruteForceNearest::find_nearest(Point query) const {
  NearestCandidate best;
  points_.scan_nearest(0, points_.size(), query, best, counter().points_visited);
  if (!best.found) return std::nullopt;
  return best.id;
}

void BruteForceNearest::find_within_radius(Point query, double radius, std::vector<std::size_t>& out) const {
  points_.scan_within(0, points_.size(), query, radius * radius, out, counter().points_visited);
}

}  // namespace replan::geometry
