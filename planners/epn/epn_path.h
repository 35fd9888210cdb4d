// EP/N's individual (Xiao et al. 1997; thesis §2.8): a path of variable length from the
// robot to the goal whose nodes carry the feasibility state b of the node and of the
// segment to the next node, and its two evaluations, eq. 2.1 for feasible paths and
// eq. 2.2 for unfeasible ones.
//
// The states are kept between evaluations: an operator that changes a few nodes forgets
// only the states of the segments it touched, and a change of the world forgets only the
// states of the segments it came near, so re-evaluating costs checks only where something
// changed. Every question about obstacles goes through the counted `known`.
//
// Where neither the thesis nor the paper decides:
// - The maps store walls as touching rectangles (strips), so an "intersection" (μ, η) is
//   a run of touching rectangles crossed without leaving them: one obstacle region, as the
//   paper's obstacles are. Counting them asks first_contact once per rectangle met along
//   the segment, plus once when the rest of it is free.
// - A segment through a static obstacle is not counted again when moving obstacles move
//   near it: it stays unfeasible whatever they do, so only its count of moving obstacles
//   may be out of date, until an edit or a new obstacle makes it count again.
// - g_i, a segment's distance to the obstacles, is measured in three steps with counted
//   checks: the two copies of the segment offset sideways by τ are free (g = τ), else the
//   two offset by τ/2 are (g = τ/2), else g = 0; two to four checks per free segment.
//   Xiao's c_i then is 0 at g >= τ and e^{a(τ - g)} - 1 below it: a path well clear of
//   obstacles is not penalised for being farther still.
// - smooth(p) is the paper's sharpest turn over the shorter of its two segments, taken on
//   the path with repeated nodes merged (a turn has no angle at a node repeated in place).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "geometry/collision/collision_checker.h"
#include "geometry/exact/primitives.h"
#include "planners/epn/epn_obstacle_boxes.h"

namespace replan::planners {

// The weights of eq. 2.1 and Xiao's clearance requirement.
struct EpnWeights {
  double distance = 1;
  double smoothness = 0;
  double clearance = 0;
  double desired_clearance = 10;   // τ, map units
  double clearance_steepness = 0;  // a, per map unit
};

// A run of touching rectangles a segment passes through, or the map's boundary.
struct ObstacleRegion {
  geometry::Box bounds;          // the rectangles' configuration-space boxes, joined
  bool static_obstacle = false;  // one of the rectangles is static (or the boundary)
  bool map_boundary = false;
};

// What evaluations learned of segments while the world stays as it is: individuals share
// many segments (crossover and copying make them), and each is asked about once.
class EpnSegmentMemo {
 public:
  struct Entry {
    std::size_t crossings = 0;
    bool crosses_static = false;
    std::optional<double> clearance_penalty;  // once measured
  };

  // The segment's entry, and whether it is new (as default-constructed, to be filled in).
  // The reference holds until the next call.
  std::pair<Entry&, bool> find_or_add(const geometry::Segment& segment);
  // The world changed. No slot is touched: the slots of earlier worlds count as empty.
  void clear();

 private:
  struct Slot {
    geometry::Segment segment;
    Entry entry;
    std::uint32_t world = 0;  // the world it was filled in; 0: never
  };
  static std::size_t hash(const geometry::Segment& segment);
  // Twice the slots, the entries of this world moved over.
  void grow();

  // Open addressing with linear probing, a power of two long and at most half full: a
  // lookup reads one or two slots in a row, where a node map chases a pointer per entry.
  std::vector<Slot> slots_;
  std::size_t filled_ = 0;   // slots of this world
  std::uint32_t world_ = 1;  // the current world's number
};

// The questions an evaluation or an operator asks of the known world, all counted; with a
// memo, a question already answered in this world is not asked again.
class EpnEvaluator {
 public:
  // With `boxes` filed for this world, a contact's box is looked up rather than searched.
  EpnEvaluator(const geometry::CollisionChecker& known, const EpnWeights& weights, EpnSegmentMemo* memo = nullptr,
               const EpnObstacleBoxes* boxes = nullptr)
      : known_(known), weights_(weights), memo_(memo), boxes_(boxes) {}

  // The obstacle regions along the segment from its source, at most `limit` of them; one
  // check per rectangle met, plus one if the segment's rest is free. Empty iff free.
  std::vector<ObstacleRegion> obstacle_regions(const geometry::Segment& segment,
                                               std::size_t limit = std::numeric_limits<std::size_t>::max()) const;
  // What evaluating a segment of `length` needs: its obstacle regions' count and whether
  // one is static (unless `known_free`: an operator checked it), and when it is free, Xiao's
  // c_i (no check when clearance has no weight). One memo lookup for both.
  struct SegmentState {
    std::size_t crossings = 0;
    bool crosses_static = false;
    double clearance_penalty = 0;
  };
  SegmentState segment_state(const geometry::Segment& segment, double length, bool known_free) const;
  bool is_free(geometry::Point point) const { return known_.is_free(point); }
  bool is_free(const geometry::Segment& segment) const { return known_.is_free(segment); }

  const geometry::CollisionChecker& known() const { return known_; }
  const EpnWeights& weights() const { return weights_; }

 private:
  // The same, into `regions` (cleared first); `length` is the segment's, as distance()
  // gives it, which evaluation has already.
  void obstacle_regions(const geometry::Segment& segment, double length, std::size_t limit,
                        std::vector<ObstacleRegion>& regions) const;
  double measure_clearance_penalty(const geometry::Segment& segment, double length) const;

  const geometry::CollisionChecker& known_;
  EpnWeights weights_;
  EpnSegmentMemo* memo_;
  const EpnObstacleBoxes* boxes_;
  // segment_state() reuses its capacity rather than allocating for every segment it walks.
  mutable std::vector<ObstacleRegion> regions_;
};

class EpnPath {
 public:
  // A node and its feasibility state b, which the next evaluation brings up to date.
  // The flags last, together: 56 bytes a node rather than 80 with them between the
  // numbers, and operators copy paths every generation.
  struct Node {
    geometry::Point point;
    std::size_t crossings = 0;     // obstacle regions the segment to the next node crosses
    double clearance_penalty = 0;  // c_i of that segment, when it is free
    double length = 0;             // of that segment: eq. 2.1 sums them, smooth(p) divides by them
    double turn = 0;               // turn_angle() at the node between its neighbours, once known
    bool point_free = true;
    bool crosses_static = false;  // one of the regions is static
    bool point_current = false;
    bool segment_current = false;
    bool clearance_current = false;
    bool length_current = false;
    bool turn_current = false;
  };

  // The robot's position first, the goal last; at least those two.
  explicit EpnPath(const std::vector<geometry::Point>& points);
  // Nodes [0, head_last] of `head` followed by nodes [tail_first, end) of `tail`: the
  // recombination of crossover. The states of the segments kept are kept.
  static EpnPath joined(const EpnPath& head, std::size_t head_last, const EpnPath& tail, std::size_t tail_first);
  // A copy with room for `extra` more nodes, for an operator about to insert them: a plain
  // copy has none, and the first insertion would move every node again.
  EpnPath copy_with_room(std::size_t extra) const;

  std::size_t size() const { return nodes_.size(); }
  const Node& node(std::size_t i) const { return nodes_[i]; }
  geometry::Point point(std::size_t i) const { return nodes_[i].point; }
  geometry::Segment segment(std::size_t i) const { return {nodes_[i].point, nodes_[i + 1].point}; }
  std::vector<geometry::Point> points() const;

  void move_node(std::size_t i, geometry::Point point);
  // The new node becomes node i; i >= 1, as the robot's node stays first.
  void insert_node(std::size_t i, geometry::Point point);
  // i >= 1.
  void erase_node(std::size_t i);
  // An operator checked that the segment from node i is free: evaluation then only
  // measures its clearance.
  void mark_segment_free(std::size_t i);
  enum class Change { appeared, moved };
  // A footprint grown by the robot's half-size and τ, and what happened inside it.
  struct ChangedRegion {
    geometry::Box box;
    Change change;
  };
  // Forgets the states that obstacles appearing or moving inside the regions may have
  // changed; no check. True if it forgot any.
  bool forget_near(const std::vector<ChangedRegion>& regions);
  // The same, with `near` for the regions near the path: its capacity is kept from one
  // call to the next.
  bool forget_near(const std::vector<ChangedRegion>& regions, std::vector<const ChangedRegion*>& near);
  void forget_all();

  // Brings every state up to date with the evaluator's world, then both evaluations.
  void evaluate(const EpnEvaluator& evaluator);

  // Meaningful once evaluated, until the next edit.
  bool evaluated() const { return evaluated_; }
  bool feasible() const { return feasible_; }
  // eq. 2.1 when feasible, eq. 2.2 otherwise; smaller is better in both.
  double cost() const { return cost_; }
  std::size_t intersections() const { return totals_.crossings; }  // μ
  double intersections_per_unfeasible_segment() const;             // η
  double length() const { return totals_.length; }                 // dist(p)
  double smoothness() const { return totals_.smoothness; }         // smooth(p), of a feasible path
  double clearance() const { return totals_.worst_clearance; }     // clear(p), of a feasible path

 private:
  EpnPath() = default;
  void forget_segment(std::size_t i);
  // smooth(p), with the turns of the nodes whose neighbours have not moved kept from the
  // evaluations before (atan2 is the dearest part of it).
  double measure_smoothness();

  std::vector<Node> nodes_;
  bool evaluated_ = false;
  bool feasible_ = false;
  double cost_ = 0;
  // What evaluate() summed over the segments as it went, for both evaluations.
  struct Totals {
    double length = 0;
    double worst_clearance = 0;  // the largest c_i
    double smoothness = 0;       // of a feasible path
    std::size_t crossings = 0;
    std::size_t unfeasible_segments = 0;
  };
  Totals totals_;
};

// The smallest box holding both.
geometry::Box joined_box(const geometry::Box& a, const geometry::Box& b);

// The turn of a -> b -> c at b, in [0, pi]; 0 where a segment has no length.
double turn_angle(geometry::Point a, geometry::Point b, geometry::Point c);

// Xiao's ranking: any feasible path is better than any unfeasible one; within each kind,
// the smaller evaluation is better. Both must be evaluated. Inline: selection and
// replacement ask it many times a generation.
inline bool is_better(const EpnPath& a, const EpnPath& b) {
  if (a.feasible() != b.feasible()) return a.feasible();
  return a.cost() < b.cost();
}

}  // namespace replan::planners
