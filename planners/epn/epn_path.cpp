#include "planners/epn/epn_path.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "geometry/exact/box_ops.h"
#include "geometry/exact/segment_box.h"
#include "planners/core/path.h"

namespace replan::planners {
namespace {

// How far past a rectangle's exit the walk starts again: far above the rounding of the
// exit point (about 1e-13 on maps of a thousand units), far below any rectangle's size.
constexpr double step_past_exit = 1e-6;

// The configuration-space box of the obstacle a contact along `segment` names: a static
// one is filed in a cell the segment crosses, else it is a moving one. The table answers
// for an id one obstacle carries; else the cells are searched.
std::optional<FiledBox> box_of(const geometry::CollisionChecker& known, const EpnObstacleBoxes* boxes,
                               geometry::ObstacleId id, const geometry::Segment& segment) {
  if (boxes) {
    if (const std::optional<FiledBox> filed = boxes->find(id)) return filed;
  }
  std::optional<FiledBox> found;
  known.static_obstacles().visit_candidates(segment, [&](const geometry::IndexedBox& candidate) {
    if (candidate.id != id) return false;
    found = FiledBox{candidate.box, true};
    return true;
  });
  if (found) return found;
  for (const geometry::IndexedBox& moving : known.moving_obstacles().boxes()) {
    if (moving.id == id) return FiledBox{moving.box, false};
  }
  return std::nullopt;
}

}  // namespace

geometry::Box joined_box(const geometry::Box& a, const geometry::Box& b) {
  return {{std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y)},
          {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y)}};
}

double turn_angle(geometry::Point a, geometry::Point b, geometry::Point c) {
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
}

std::vector<ObstacleRegion> EpnEvaluator::obstacle_regions(const geometry::Segment& segment, std::size_t limit) const {
  std::vector<ObstacleRegion> regions;
  obstacle_regions(segment, distance(segment.source, segment.target), limit, regions);
  return regions;
}

void EpnEvaluator::obstacle_regions(const geometry::Segment& segment, double length, std::size_t limit,
                                    std::vector<ObstacleRegion>& regions) const {
  regions.clear();
  double resume = 0;         // where the walk goes on, as a parameter of `segment`
  double previous_exit = 0;  // where it left the last rectangle
  while (true) {
    const geometry::Segment rest = resume == 0 ? segment : geometry::Segment{point_at(segment, resume), segment.target};
    const auto contact = known_.first_contact(rest);
    if (!contact) break;
    const std::optional<FiledBox> met =
        contact->obstacle == geometry::map_boundary_id ? std::nullopt : box_of(known_, boxes_, contact->obstacle, rest);
    const double entry = resume + contact->parameter * (1 - resume);
    const bool continues_region = !regions.empty() && !regions.back().map_boundary && met &&
                                  (entry - previous_exit) * length <= 2 * step_past_exit;
    if (continues_region) {
      regions.back().bounds = joined_box(regions.back().bounds, met->box);
      regions.back().static_obstacle = regions.back().static_obstacle || met->static_obstacle;
    } else {
      if (regions.size() == limit) break;
      regions.push_back(met ? ObstacleRegion{met->box, met->static_obstacle, false} : ObstacleRegion{{}, true, true});
    }
    // Beyond the map's boundary nothing more is counted.
    if (!met) break;
    previous_exit = resume + geometry::exit_parameter(rest, met->box) * (1 - resume);
    if (previous_exit >= 1 || length == 0) break;
    resume = previous_exit + step_past_exit / length;
    if (resume >= 1) break;
  }
}

std::size_t EpnSegmentMemo::hash(const geometry::Segment& segment) {
  std::uint64_t hash = 0;
  for (const double coordinate : {segment.source.x, segment.source.y, segment.target.x, segment.target.y}) {
    // -0 and 0 are equal coordinates, so they hash alike.
    const std::uint64_t bits = coordinate == 0 ? 0 : std::bit_cast<std::uint64_t>(coordinate);
    hash = (hash ^ bits) * 0x9e3779b97f4a7c15ULL;
    hash ^= hash >> 29;
  }
  return static_cast<std::size_t>(hash);
}

void EpnSegmentMemo::clear() {
  filled_ = 0;
  if (++world_ != 0) return;
  // After 2^32 - 1 worlds the numbers start again: every slot is emptied once.
  for (Slot& slot : slots_) slot.world = 0;
  world_ = 1;
}

void EpnSegmentMemo::grow() {
  std::vector<Slot> old(std::max<std::size_t>(2 * slots_.size(), 1024));
  old.swap(slots_);
  const std::size_t mask = slots_.size() - 1;
  for (const Slot& slot : old) {
    if (slot.world != world_) continue;
    std::size_t i = hash(slot.segment) & mask;
    while (slots_[i].world == world_) i = (i + 1) & mask;
    slots_[i] = slot;
  }
}

std::pair<EpnSegmentMemo::Entry&, bool> EpnSegmentMemo::find_or_add(const geometry::Segment& segment) {
  if (2 * (filled_ + 1) > slots_.size()) grow();
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = hash(segment) & mask;; i = (i + 1) & mask) {
    Slot& slot = slots_[i];
    if (slot.world != world_) {
      slot = Slot{segment, {}, world_};
      ++filled_;
      return {slot.entry, true};
    }
    if (slot.segment == segment) return {slot.entry, false};
  }
}

EpnEvaluator::SegmentState EpnEvaluator::segment_state(const geometry::Segment& segment, double length,
                                                       bool known_free) const {
  const bool measures_clearance = weights_.clearance != 0;
  if (known_free && !measures_clearance) return {};
  EpnSegmentMemo::Entry* entry = nullptr;
  bool added = true;
  if (memo_) {
    const std::pair<EpnSegmentMemo::Entry&, bool> found = memo_->find_or_add(segment);
    entry = &found.first;
    added = found.second;
  }
  SegmentState state;
  if (!known_free) {
    if (added) {
      obstacle_regions(segment, length, std::numeric_limits<std::size_t>::max(), regions_);
      state.crossings = regions_.size();
      state.crosses_static = std::any_of(regions_.begin(), regions_.end(),
                                         [](const ObstacleRegion& region) { return region.static_obstacle; });
      if (entry) {
        entry->crossings = state.crossings;
        entry->crosses_static = state.crosses_static;
      }
    } else {
      state.crossings = entry->crossings;
      state.crosses_static = entry->crosses_static;
    }
  }
  // A segment first met as free is entered as free: only free segments are measured.
  if (state.crossings > 0 || !measures_clearance) return state;
  if (entry && entry->clearance_penalty) {
    state.clearance_penalty = *entry->clearance_penalty;
  } else {
    state.clearance_penalty = measure_clearance_penalty(segment, length);
    if (entry) entry->clearance_penalty = state.clearance_penalty;
  }
  return state;
}

double EpnEvaluator::measure_clearance_penalty(const geometry::Segment& segment, double length) const {
  // A segment of no length has no side; any direction will do.
  const double normal_x = length > 0 ? -(segment.target.y - segment.source.y) / length : 0;
  const double normal_y = length > 0 ? (segment.target.x - segment.source.x) / length : 1;
  const auto clear_by = [&](double offset) {
    for (const double side : {offset, -offset}) {
      const geometry::Point shift{side * normal_x, side * normal_y};
      const geometry::Segment beside{{segment.source.x + shift.x, segment.source.y + shift.y},
                                     {segment.target.x + shift.x, segment.target.y + shift.y}};
      if (!known_.is_free(beside)) return false;
    }
    return true;
  };
  const double tau = weights_.desired_clearance;
  if (clear_by(tau)) return 0;
  const double gap = clear_by(tau / 2) ? tau / 2 : 0;
  return std::expm1(weights_.clearance_steepness * (tau - gap));
}

EpnPath::EpnPath(const std::vector<geometry::Point>& points) {
  if (points.size() < 2) throw std::invalid_argument("EpnPath: a path needs the robot's position and the goal");
  nodes_.reserve(points.size());
  for (const geometry::Point point : points) nodes_.push_back(Node{point});
}

EpnPath EpnPath::joined(const EpnPath& head, std::size_t head_last, const EpnPath& tail, std::size_t tail_first) {
  EpnPath path;
  path.nodes_.assign(head.nodes_.begin(), head.nodes_.begin() + static_cast<std::ptrdiff_t>(head_last + 1));
  path.nodes_.insert(path.nodes_.end(), tail.nodes_.begin() + static_cast<std::ptrdiff_t>(tail_first),
                     tail.nodes_.end());
  path.forget_segment(head_last);
  return path;
}

EpnPath EpnPath::copy_with_room(std::size_t extra) const {
  EpnPath copy;
  copy.nodes_.reserve(nodes_.size() + extra);
  copy.nodes_ = nodes_;  // within the capacity reserved
  copy.evaluated_ = evaluated_;
  copy.feasible_ = feasible_;
  copy.cost_ = cost_;
  copy.totals_ = totals_;
  return copy;
}

std::vector<geometry::Point> EpnPath::points() const {
  std::vector<geometry::Point> points;
  points.reserve(nodes_.size());
  for (const Node& node : nodes_) points.push_back(node.point);
  return points;
}

void EpnPath::forget_segment(std::size_t i) {
  nodes_[i].segment_current = false;
  nodes_[i].clearance_current = false;
  nodes_[i].length_current = false;
  // The turns at both its ends are between it and their other segments.
  nodes_[i].turn_current = false;
  if (i + 1 < nodes_.size()) nodes_[i + 1].turn_current = false;
  evaluated_ = false;
}

void EpnPath::move_node(std::size_t i, geometry::Point point) {
  nodes_[i].point = point;
  nodes_[i].point_current = false;
  if (i + 1 < nodes_.size()) forget_segment(i);
  if (i > 0) forget_segment(i - 1);
  evaluated_ = false;
}

void EpnPath::insert_node(std::size_t i, geometry::Point point) {
  nodes_.insert(nodes_.begin() + static_cast<std::ptrdiff_t>(i), Node{point});
  forget_segment(i - 1);
  nodes_[i + 1].turn_current = false;  // its node before is the new one
}

void EpnPath::erase_node(std::size_t i) {
  nodes_.erase(nodes_.begin() + static_cast<std::ptrdiff_t>(i));
  forget_segment(i - 1);
}

void EpnPath::mark_segment_free(std::size_t i) {
  forget_segment(i);
  nodes_[i].crossings = 0;
  nodes_[i].crosses_static = false;
  nodes_[i].segment_current = true;
}

bool EpnPath::forget_near(const std::vector<ChangedRegion>& regions) {
  std::vector<const ChangedRegion*> near;
  return forget_near(regions, near);
}

bool EpnPath::forget_near(const std::vector<ChangedRegion>& regions, std::vector<const ChangedRegion*>& near) {
  // Only the regions that reach the path's bounding box can reach a node or a segment.
  geometry::Box extent{nodes_.front().point, nodes_.front().point};
  for (const Node& node : nodes_) extent = joined_box(extent, {node.point, node.point});
  near.clear();
  for (const ChangedRegion& region : regions) {
    if (geometry::overlaps(extent, region.box)) near.push_back(&region);
  }
  if (near.empty()) return false;
  // By left edge, so that a segment's walk over them stops at the first beyond its right.
  std::sort(near.begin(), near.end(),
            [](const ChangedRegion* a, const ChangedRegion* b) { return a->box.min.x < b->box.min.x; });
  bool forgot = false;
  const std::size_t last = nodes_.size() - 1;
  // Segment by segment, against the regions its bounding box reaches. A node inside a
  // region is in the bounding box of its segments too (both boxes are closed), so each
  // node is tested with its outgoing segment, and the goal with the last.
  for (std::size_t i = 0; i < last; ++i) {
    const geometry::Segment here = segment(i);
    const geometry::Box bounds = geometry::bounding_box(here);
    // A segment through a static obstacle stays unfeasible whatever the moving ones do.
    const bool only_appearing = nodes_[i].segment_current && nodes_[i].crosses_static;
    bool segment_forgotten = false;
    for (const ChangedRegion* region : near) {
      if (region->box.min.x > bounds.max.x) break;
      if (!geometry::overlaps(bounds, region->box)) continue;
      for (const std::size_t end : {i, i + 1}) {
        if ((end == i || end == last) && geometry::contains(region->box, nodes_[end].point)) {
          nodes_[end].point_current = false;
          forgot = true;
        }
      }
      if (segment_forgotten || (only_appearing && region->change == Change::moved)) continue;
      if (geometry::do_intersect(here, region->box)) {
        forget_segment(i);
        segment_forgotten = true;
        forgot = true;
      }
    }
  }
  if (forgot) evaluated_ = false;
  return forgot;
}

void EpnPath::forget_all() {
  for (Node& node : nodes_) node.point_current = node.segment_current = node.clearance_current = false;
  evaluated_ = false;
}

void EpnPath::evaluate(const EpnEvaluator& evaluator) {
  const std::size_t last = nodes_.size() - 1;
  // In locals, which stay in registers: the nodes written in the loop might be them.
  bool feasible = true;
  Totals totals;
  for (std::size_t i = 0; i < last; ++i) {
    Node& node = nodes_[i];
    if (!node.length_current) {
      node.length = distance(node.point, nodes_[i + 1].point);
      node.length_current = true;
    }
    const bool known_free = node.segment_current && node.crossings == 0;
    if (!node.segment_current || (known_free && !node.clearance_current)) {
      const EpnEvaluator::SegmentState state = evaluator.segment_state(segment(i), node.length, known_free);
      if (!node.segment_current) {
        node.crossings = state.crossings;
        node.crosses_static = state.crosses_static;
        node.segment_current = true;
      }
      node.clearance_current = node.crossings == 0;
      if (node.clearance_current) node.clearance_penalty = state.clearance_penalty;
    }
    feasible = feasible && node.crossings == 0;
    // In the order of the segments, as eq. 2.1 and 2.2 take them.
    totals.length += node.length;
    totals.worst_clearance = std::max(totals.worst_clearance, node.clearance_penalty);
    totals.crossings += node.crossings;
    totals.unfeasible_segments += node.crossings > 0 ? 1 : 0;
  }
  feasible_ = feasible;
  totals_ = totals;
  for (std::size_t i = 0; i <= last; ++i) {
    Node& node = nodes_[i];
    if (node.point_current) continue;
    // A node with a free segment on either side is free itself.
    const bool on_free_segment = (i > 0 && nodes_[i - 1].crossings == 0) || (i < last && node.crossings == 0);
    node.point_free = on_free_segment || evaluator.is_free(node.point);
    node.point_current = true;
  }
  const EpnWeights& w = evaluator.weights();
  if (feasible_) totals_.smoothness = measure_smoothness();
  cost_ = feasible_ ? w.distance * length() + w.smoothness * smoothness() + w.clearance * clearance()
                    : static_cast<double>(intersections()) + intersections_per_unfeasible_segment();
  evaluated_ = true;
}

double EpnPath::intersections_per_unfeasible_segment() const {
  return totals_.unfeasible_segments == 0
             ? 0
             : static_cast<double>(totals_.crossings) / static_cast<double>(totals_.unfeasible_segments);
}

double EpnPath::measure_smoothness() {
  // Over the corners, the path with repeated nodes merged: the last two met, a and b.
  // The node before c is b or b repeated, so the length of its segment is |bc|.
  double sharpest = 0;
  std::size_t corners = 0;
  geometry::Point a{}, b{};
  std::size_t b_index = 0;  // the first node of b's run, whose node before is a
  double ab = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const geometry::Point c = nodes_[i].point;
    if (corners > 0 && c == b) continue;
    const double bc = corners > 0 ? nodes_[i - 1].length : 0;
    // No turn exceeds pi < 4: a corner whose segments are too long to beat the sharpest so
    // far is passed without its angle.
    if (corners >= 2) {
      const double shorter = std::min(ab, bc);
      if (!(4 / shorter <= sharpest)) {
        // b not repeated: its turn is that of its node between its neighbours, kept.
        Node& corner = nodes_[b_index];
        if (b_index + 1 == i && !corner.turn_current) {
          corner.turn = turn_angle(a, b, c);
          corner.turn_current = true;
        }
        const double turn = b_index + 1 == i ? corner.turn : turn_angle(a, b, c);
        sharpest = std::max(sharpest, turn / shorter);
      }
    }
    a = b;
    b = c;
    b_index = i;
    ab = bc;
    ++corners;
  }
  return sharpest;
}

}  // namespace replan::planners
