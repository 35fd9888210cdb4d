#include "geometry/nearest/logarithmic_nearest.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "geometry/nearest/block_nth_element.h"

namespace replan::geometry {
namespace {

// Heap slots the splits of a tree over `count` points need: 2^depth - 1, where depth
// counts the splits on the path through the larger halves.
std::size_t split_slots_for(std::size_t count) {
  std::size_t slots = 0;
  for (std::size_t range = count; range > StaticKdTree::leaf_size; range -= range / 2) {
    slots = 2 * slots + 1;
  }
  return slots;
}

double coordinate(Point point, int axis) { return axis == 0 ? point.x : point.y; }

}  // namespace

void StaticKdTree::build(std::span<Entry> entries) {
  clear();
  if (entries.empty()) return;
  bounds_ = {entries.front().point, entries.front().point};
  for (const Entry& entry : entries) {
    bounds_.min = {std::min(bounds_.min.x, entry.point.x), std::min(bounds_.min.y, entry.point.y)};
    bounds_.max = {std::max(bounds_.max.x, entry.point.x), std::max(bounds_.max.y, entry.point.y)};
  }
  splits_.resize(split_slots_for(entries.size()));
  build_node(0, entries);
  points_.reserve(entries.size());
  handles_.reserve(entries.size());
  for (const Entry& entry : entries) {
    points_.push_back(entry.id, entry.point);
    handles_.push_back(entry.handle);
  }
}

void StaticKdTree::build_node(std::size_t node, std::span<Entry> entries) {
  if (entries.size() <= leaf_size) return;
  Box spread{entries.front().point, entries.front().point};
  for (const Entry& entry : entries) {
    spread.min = {std::min(spread.min.x, entry.point.x), std::min(spread.min.y, entry.point.y)};
    spread.max = {std::max(spread.max.x, entry.point.x), std::max(spread.max.y, entry.point.y)};
  }
  const int axis = spread.width() >= spread.height() ? 0 : 1;
  // The search recomputes this middle from the range, so nodes need store no bounds.
  const auto middle = entries.begin() + static_cast<std::ptrdiff_t>(entries.size() / 2);
  // One key per axis, so that the selection's inner loop does not test the axis.
  if (axis == 0) {
    block_nth_element(entries.begin(), middle, entries.end(), [](const Entry& entry) { return entry.point.x; });
  } else {
    block_nth_element(entries.begin(), middle, entries.end(), [](const Entry& entry) { return entry.point.y; });
  }
  splits_[node] = {coordinate(middle->point, axis), axis};
  const std::size_t lower_size = entries.size() / 2;
  build_node(2 * node + 1, entries.first(lower_size));
  build_node(2 * node + 2, entries.subspan(lower_size));
}

void StaticKdTree::clear() {
  points_.clear();
  handles_.clear();
  splits_.clear();
  tombstones_ = 0;
}

void StaticKdTree::make_tombstone(std::size_t slot) {
  points_.make_tombstone(slot);
  ++tombstones_;
}

void StaticKdTree::append_live_entries(std::vector<Entry>& out) const {
  for (std::size_t slot = 0; slot < points_.size(); ++slot) {
    if (!points_.is_tombstone(slot)) out.push_back({points_.point(slot), points_.id(slot), handles_[slot]});
  }
}

StaticKdTree::CellGap StaticKdTree::gap_to_bounds(Point query) const {
  return {std::max({bounds_.min.x - query.x, 0.0, query.x - bounds_.max.x}),
          std::max({bounds_.min.y - query.y, 0.0, query.y - bounds_.max.y})};
}

// Lower slots hold coordinates <= the split value and upper slots >= it, so every point of
// the far side is at least |query - split| away along the split's axis, and at least as
// far as the current cell along the other. Rounding is monotone, so each point's computed
// squared distance is at least the computed squared gap: pruning when that exceeds the
// best distance is exact, and a far point at an equal distance (a tie a smaller id may
// win) is never pruned. The gap is recomputed from its two components rather than
// updated by subtraction, which could round it too high.
//
// Depth first, near side first, without recursion: each far side waits on a stack and is
// tested against the best distance when its turn comes, after the near side is done.
void StaticKdTree::nearest(Point query, NearestCandidate& best, std::uint64_t& visited) const {
  if (empty()) return;
  struct Pending {
    std::size_t node, begin, end;
    CellGap gap;
  };
  // One far side waits per split on the path, and a path has fewer than 64 splits.
  std::array<Pending, 64> pending;
  pending[0] = {0, 0, points_.size(), gap_to_bounds(query)};
  std::size_t waiting = 1;
  while (waiting != 0) {
    auto [node, begin, end, gap] = pending[--waiting];
    if (gap.squared() > best.squared_distance) continue;
    while (end - begin > leaf_size) {
      const std::size_t middle = begin + (end - begin) / 2;
      const Split& split = splits_[node];
      const double offset = coordinate(query, split.axis) - split.value;
      CellGap far_gap = gap;
      (split.axis == 0 ? far_gap.x : far_gap.y) = offset;
      if (offset < 0) {
        pending[waiting++] = {2 * node + 2, middle, end, far_gap};
        node = 2 * node + 1;
        end = middle;
      } else {
        pending[waiting++] = {2 * node + 1, begin, middle, far_gap};
        node = 2 * node + 2;
        begin = middle;
      }
    }
    points_.scan_nearest(begin, end, query, best, visited);
  }
}

void StaticKdTree::within(Point query, double squared_radius, std::vector<std::size_t>& out,
                          std::uint64_t& visited) const {
  if (empty()) return;
  const CellGap gap = gap_to_bounds(query);
  if (gap.squared() > squared_radius) return;
  within_in(0, 0, points_.size(), query, squared_radius, gap, out, visited);
}

// Pruned like nearest(), against the radius.
void StaticKdTree::within_in(std::size_t node, std::size_t begin, std::size_t end, Point query, double squared_radius,
                             CellGap gap, std::vector<std::size_t>& out, std::uint64_t& visited) const {
  if (end - begin <= leaf_size) {
    points_.scan_within(begin, end, query, squared_radius, out, visited);
    return;
  }
  const std::size_t middle = begin + (end - begin) / 2;
  const Split& split = splits_[node];
  const double offset = coordinate(query, split.axis) - split.value;
  CellGap far_gap = gap;
  (split.axis == 0 ? far_gap.x : far_gap.y) = offset;
  const bool far_reached = far_gap.squared() <= squared_radius;
  if (offset < 0 || far_reached) {
    within_in(2 * node + 1, begin, middle, query, squared_radius, offset < 0 ? gap : far_gap, out, visited);
  }
  if (offset >= 0 || far_reached) {
    within_in(2 * node + 2, middle, end, query, squared_radius, offset >= 0 ? gap : far_gap, out, visited);
  }
}

// Gives `id` a handle; throws, changing nothing, if `id` already has one.
std::size_t LogarithmicNearest::new_handle(std::size_t id) {
  const bool reuse_handle = !free_handles_.empty();
  const std::size_t handle = reuse_handle ? free_handles_.back() : location_by_handle_.size();
  if (id < dense_id_limit) {
    if (id >= handle_by_small_id_.size()) handle_by_small_id_.resize(id + 1, no_handle);
    if (handle_by_small_id_[id] != no_handle) {
      throw std::invalid_argument("LogarithmicNearest::insert: id already present");
    }
    handle_by_small_id_[id] = handle;
  } else if (!handle_by_large_id_.try_emplace(id, handle).second) {
    throw std::invalid_argument("LogarithmicNearest::insert: id already present");
  }
  ++size_;
  if (reuse_handle) {
    free_handles_.pop_back();
  } else {
    location_by_handle_.emplace_back();
  }
  return handle;
}

std::size_t* LogarithmicNearest::handle_of(std::size_t id) {
  if (id < dense_id_limit) return id < handle_by_small_id_.size() ? &handle_by_small_id_[id] : nullptr;
  const auto found = handle_by_large_id_.find(id);
  return found == handle_by_large_id_.end() ? nullptr : &found->second;
}

// `id` must be present.
void LogarithmicNearest::forget_id(std::size_t id) {
  if (id < dense_id_limit) {
    handle_by_small_id_[id] = no_handle;
  } else {
    handle_by_large_id_.erase(id);
  }
  --size_;
}

void LogarithmicNearest::insert(std::size_t id, Point point) {
  append_to_buffer({point, id, new_handle(id)});
  if (buffer_.size() == buffer_capacity) merge_buffer_into_trees();
}

void LogarithmicNearest::insert_many(std::span<const IdentifiedPoint> items) {
  // Fewer than a buffer's worth may leave a merge to come; inserting them singly does that.
  if (items.size() < buffer_capacity) {
    NearestNeighbors::insert_many(items);
    return;
  }
  merge_scratch_.clear();
  for (auto item = items.begin(); item != items.end(); ++item) {
    try {
      merge_scratch_.push_back({item->point, item->id, new_handle(item->id)});
    } catch (const std::invalid_argument&) {
      for (const StaticKdTree::Entry& entry : merge_scratch_) {
        forget_id(entry.id);
        free_handles_.push_back(entry.handle);
      }
      throw;
    }
  }
  move_buffer_into(merge_scratch_);
  // Every level below the one built is emptied into it, so each level still holds at most
  // buffer_capacity * 2^j points, the bound the buffer's merges rely on.
  std::size_t level = 0;
  for (;; ++level) {
    if (level == levels_.size()) levels_.emplace_back();
    if (!levels_[level].empty()) {
      levels_[level].append_live_entries(merge_scratch_);
      tombstones_ -= levels_[level].tombstone_count();
      levels_[level].clear();
    }
    if (merge_scratch_.size() <= buffer_capacity << level) break;
  }
  build_level(level, merge_scratch_);
}

void LogarithmicNearest::remove(std::size_t id) {
  const std::size_t* found = handle_of(id);
  if (found == nullptr || *found == no_handle) {
    throw std::invalid_argument("LogarithmicNearest::remove: id not present");
  }
  const std::size_t handle = *found;
  forget_id(id);
  free_handles_.push_back(handle);
  const Location location = location_by_handle_[handle];
  if (location.level != in_buffer) {
    levels_[location.level].make_tombstone(location.slot);
    ++tombstones_;
    if (2 * tombstones_ > size()) rebuild_without_tombstones();
    return;
  }
  const std::size_t last = buffer_.size() - 1;
  if (location.slot != last) {
    const std::size_t moved = buffer_handles_[last];
    buffer_handles_[location.slot] = moved;
    location_by_handle_[moved].slot = location.slot;
  }
  buffer_.swap_remove(location.slot);
  buffer_handles_.pop_back();
}

void LogarithmicNearest::clear() {
  buffer_.clear();
  buffer_handles_.clear();
  levels_.clear();
  tombstones_ = 0;
  handle_by_small_id_.clear();
  handle_by_large_id_.clear();
  size_ = 0;
  location_by_handle_.clear();
  free_handles_.clear();
}

std::optional<std::size_t> LogarithmicNearest::find_nearest(Point query) const {
  NearestCandidate best;
  // The largest trees most likely hold the answer; the bound they give prunes the rest,
  // and lets the buffer's vectorised pass skip its blocks.
  std::uint64_t& visited = counter().points_visited;
  for (auto level = levels_.rbegin(); level != levels_.rend(); ++level) level->nearest(query, best, visited);
  buffer_.scan_nearest(0, buffer_.size(), query, best, visited);
  if (!best.found) return std::nullopt;
  return best.id;
}

void LogarithmicNearest::find_within_radius(Point query, double radius, std::vector<std::size_t>& out) const {
  const double squared_radius = radius * radius;
  std::uint64_t& visited = counter().points_visited;
  buffer_.scan_within(0, buffer_.size(), query, squared_radius, out, visited);
  for (const StaticKdTree& tree : levels_) tree.within(query, squared_radius, out, visited);
}

// The binary counter's carry: the full buffer and levels 0 .. j-1 become level j.
void LogarithmicNearest::merge_buffer_into_trees() {
  merge_scratch_.clear();
  move_buffer_into(merge_scratch_);
  std::size_t level = 0;
  for (; level < levels_.size() && !levels_[level].empty(); ++level) {
    levels_[level].append_live_entries(merge_scratch_);
    tombstones_ -= levels_[level].tombstone_count();
    levels_[level].clear();
  }
  if (level == levels_.size()) levels_.emplace_back();
  build_level(level, merge_scratch_);
}

// Lays the live points out as if they had been inserted afresh: the buffer takes the
// remainder modulo its capacity, and level j is occupied for each 1 bit j of the
// quotient.
void LogarithmicNearest::rebuild_without_tombstones() {
  merge_scratch_.clear();
  move_buffer_into(merge_scratch_);
  for (StaticKdTree& tree : levels_) tree.append_live_entries(merge_scratch_);
  levels_.clear();
  tombstones_ = 0;

  const std::span<StaticKdTree::Entry> entries(merge_scratch_);
  const std::size_t in_trees = entries.size() - entries.size() % buffer_capacity;
  for (const StaticKdTree::Entry& entry : entries.subspan(in_trees)) append_to_buffer(entry);
  const std::size_t full_buffers = in_trees / buffer_capacity;
  std::size_t next = 0;
  for (std::size_t level = 0; (full_buffers >> level) != 0; ++level) {
    levels_.emplace_back();
    if (((full_buffers >> level) & 1) == 0) continue;
    const std::size_t count = buffer_capacity << level;
    build_level(level, entries.subspan(next, count));
    next += count;
  }
}

void LogarithmicNearest::move_buffer_into(std::vector<StaticKdTree::Entry>& entries) {
  for (std::size_t slot = 0; slot < buffer_.size(); ++slot) {
    entries.push_back({buffer_.point(slot), buffer_.id(slot), buffer_handles_[slot]});
  }
  buffer_.clear();
  buffer_handles_.clear();
}

void LogarithmicNearest::append_to_buffer(const StaticKdTree::Entry& entry) {
  location_by_handle_[entry.handle] = {in_buffer, buffer_.size()};
  buffer_.push_back(entry.id, entry.point);
  buffer_handles_.push_back(entry.handle);
}

void LogarithmicNearest::build_level(std::size_t level, std::span<StaticKdTree::Entry> entries) {
  StaticKdTree& tree = levels_[level];
  tree.build(entries);
  for (std::size_t slot = 0; slot < tree.slot_count(); ++slot) {
    location_by_handle_[tree.handle(slot)] = {level, slot};
  }
}

}  // namespace replan::geometry
