#include "planners/multistage/multistage.h"

#include "planners/core/parameter_table.h"
#include "planners/core/post_process.h"
#include "planners/multistage/local_search_operators.h"

namespace replan::planners {

MultistagePlanner::MultistagePlanner(PlannerSetup setup, const MultistageParameters& parameters)
    : setup_(std::move(setup)), vicinity_(parameters.vicinity), restart_seconds_(parameters.restart_seconds) {}

void MultistagePlanner::plan(const PlanningContext& context, const Budget& budget) {
  take_back_offered_part();
  if (route_.empty() && !search_) start_search(context);
  std::optional<Collision> collision;
  for (;;) {
    if (search_ && !search_for_route(context, budget)) return;
    collision = first_collision(context.known, 0);
    if (!collision || !restart_is_due(*collision, context.now)) break;
    start_search(context);
  }
  if (collision) collision = repair(*collision, context.known, budget);
  // Algorithm 3.4 ends every call with postProcess, blocked or free: it only puts free
  // shortcuts in place of waypoints, but it may move or remove the blocked segment.
  if (!post_processed_ || !context.changes.empty()) {
    route_ = post_process(Path(route_), context.known).waypoints();
    post_processed_ = true;
    if (collision) collision = first_collision(context.known, 0);
  }
  if (!collision) blockage_.reset();
  offered_ = collision ? collision->segment + 1 : route_.size();
  path_ = Path(std::vector<geometry::Point>(route_.begin(), route_.begin() + static_cast<std::ptrdiff_t>(offered_)));
}

void MultistagePlanner::append_tree_edges(std::vector<geometry::Segment>& out) const {
  if (search_) search_->append_edges(out);
}

void MultistagePlanner::take_back_offered_part() {
  if (path_.empty()) return;
  // The robot drove along the offered part; it ends where the rest of the route begins.
  std::vector<geometry::Point> driven_on = path_.waypoints();
  driven_on.insert(driven_on.end(), route_.begin() + static_cast<std::ptrdiff_t>(offered_), route_.end());
  route_ = std::move(driven_on);
  path_.clear();
}

void MultistagePlanner::start_search(const PlanningContext& context) {
  search_.emplace(context.robot, context.goal, setup_.nearest_neighbors, setup_.lookups,
                  geometry::ObstacleScope::static_only);
  route_.clear();
  blockage_.reset();
  ++restarts_;
}

bool MultistagePlanner::search_for_route(const PlanningContext& context, const Budget& budget) {
  while (!search_->connected()) {
    if (budget.exhausted()) return false;
    search_->iterate(setup_.random, context.known);
  }
  route_ = search_->path();
  search_.reset();
  post_processed_ = false;
  return true;
}

std::optional<MultistagePlanner::Collision> MultistagePlanner::first_collision(const geometry::CollisionChecker& known,
                                                                               std::size_t from) const {
  for (std::size_t i = from; i + 1 < route_.size(); ++i) {
    if (const auto contact = known.first_contact({route_[i], route_[i + 1]})) return Collision{i, contact->obstacle};
  }
  return std::nullopt;
}

bool MultistagePlanner::restart_is_due(const Collision& collision, double now) {
  if (!blockage_ || blockage_->obstacle != collision.obstacle) blockage_ = Blockage{collision.obstacle, now};
  return now - blockage_->since >= restart_seconds_;
}

std::optional<MultistagePlanner::Collision> MultistagePlanner::repair(Collision collision,
                                                                      const geometry::CollisionChecker& known,
                                                                      const Budget& budget) {
  post_processed_ = false;
  while (!budget.exhausted()) {
    const std::size_t segment = collision.segment;
    try_arc(route_, segment, vicinity_, known, setup_.random);
    // The robot is the route's first point and stays: then mut moves the segment's other end.
    const std::size_t moved = segment > 0 ? segment : 1;
    if (moved + 1 < route_.size()) try_mutation(route_, moved, vicinity_, known, setup_.random);
    const auto next = first_collision(known, segment);
    if (!next) return std::nullopt;
    collision = *next;
  }
  return collision;
}

namespace {

const ParameterTable<MultistageParameters>& multistage_parameter_table() {
  using Table = ParameterTable<MultistageParameters>;
  static const Table table({
      Table::number(
          "vicinity", 1, 400, [](auto& s) -> auto& { return s.vicinity; },
          "half-width in map units of the interval arc and mut draw offsets from, not given in the thesis: twice a "
          "moving obstacle's width grown by the robot (10 + 2 x 5 units), so that a draw often clears one, and the "
          "fastest of 10, 20, 40, 80 and 150 on both dynamic maps"),
      Table::number(
          "restart_seconds", 0.05, 300, [](auto& s) -> auto& { return s.restart_seconds; },
          "seconds of meeting the same obstacle first along the path before restarting with a new RRT-Connect "
          "path: the thesis's hand-tuned one second (section 4.2)"),
  });
  return table;
}

}  // namespace

PlannerDescription multistage_description() {
  return {"multistage",
          "the thesis's planner: an RRT-Connect path ignoring moving obstacles, repaired by arc and mut at its first "
          "collision and shortened greedily; a new RRT-Connect path after a second blocked by one obstacle",
          multistage_parameter_table().declarations(),
          planner_factory<MultistagePlanner>(multistage_parameter_table())};
}

}  // namespace replan::planners
