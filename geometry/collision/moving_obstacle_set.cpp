#include "geometry/collision/moving_obstacle_set.h"

#include <algorithm>
#include <stdexcept>

#include "geometry/exact/exact_segment_box.h"
#include "geometry/exact/segment_box.h"

namespace replan::geometry {

MovingObstacleSet::MovingObstacleSet(const Box& domain, double cell_size) : grid_(domain, cell_size) {}

void MovingObstacleSet::file(std::uint32_t slot) {
  filed_under_[slot] = grid_.cells_of(boxes_[slot].box);
  grid_.for_each_cell(filed_under_[slot], [&](std::size_t cell) { cells_[cell].push_back(slot); });
}

void MovingObstacleSet::unfile(std::uint32_t slot) {
  grid_.for_each_cell(filed_under_[slot], [&](std::size_t cell) {
    std::vector<std::uint32_t>& slots = cells_[cell];
    *std::find(slots.begin(), slots.end(), slot) = slots.back();
    slots.pop_back();
  });
}

void MovingObstacleSet::set(ObstacleId id, const Box& box) {
  const auto [found, inserted] = slot_of_.try_emplace(id, static_cast<std::uint32_t>(boxes_.size()));
  const std::uint32_t slot = found->second;
  if (inserted) {
    if (cells_.empty()) cells_.resize(grid_.cell_count());
    boxes_.push_back({box, id});
    filed_under_.emplace_back();
    file(slot);
    return;
  }
  boxes_[slot].box = box;
  if (grid_.cells_of(box) == filed_under_[slot]) return;
  unfile(slot);
  file(slot);
}

void MovingObstacleSet::erase(ObstacleId id) {
  const auto found = slot_of_.find(id);
  if (found == slot_of_.end()) throw std::invalid_argument("MovingObstacleSet::erase: no such obstacle");
  // Rare (a moving obstacle leaves the world): keep the order of the rest, refile all.
  const std::uint32_t erased = found->second;
  for (std::uint32_t slot = 0; slot < boxes_.size(); ++slot) unfile(slot);
  boxes_.erase(boxes_.begin() + erased);
  filed_under_.pop_back();
  slot_of_.erase(found);
  for (std::uint32_t slot = 0; slot < boxes_.size(); ++slot) {
    slot_of_[boxes_[slot].id] = slot;
    file(slot);
  }
}

bool MovingObstacleSet::is_free(Point p, CollisionWork& work) const {
  ++work.cells_walked;
  if (cells_.empty()) return true;
  for (const std::uint32_t slot : cells_[grid_.cell_index(p)]) {
    ++work.moving_rectangles_tested;
    if (contains(boxes_[slot].box, p)) return false;
  }
  return true;
}

bool MovingObstacleSet::is_free(const Segment& s, CollisionWork& work) const {
  if (boxes_.empty()) return true;  // static maps: no walk over empty cells
  return !grid_.walk(
      s,
      [&](std::size_t cell) {
        ++work.cells_walked;
        for (const std::uint32_t slot : cells_[cell]) {
          ++work.moving_rectangles_tested;
          if (exact::segment_meets_box(s, boxes_[slot].box)) return true;
        }
        return false;
      },
      [](double) { return false; });
}

std::optional<Contact> MovingObstacleSet::first_contact(const Segment& s, CollisionWork& work) const {
  // An obstacle in several cells is met more than once; keep_first makes that harmless.
  std::optional<Contact> first;
  if (boxes_.empty()) return first;
  grid_.walk(
      s,
      [&](std::size_t cell) {
        ++work.cells_walked;
        work.moving_rectangles_tested += cells_[cell].size();
        for (const std::uint32_t slot : cells_[cell]) {
          const IndexedBox& b = boxes_[slot];
          if (!exact::segment_meets_box(s, b.box)) continue;
          const double t = entry_parameter(s, b.box);
          keep_first(first, {b.id, t, point_at(s, t)});
        }
        return false;
      },
      [&](double unvisited_entry_bound) {
        return first && first->parameter + entry_order_tolerance < unvisited_entry_bound;
      });
  return first;
}

}  // namespace replan::geometry
