#include "planners/ret/ret.h"

#include <algorithm>
#include <cstdlib>

#include "planners/core/extend.h"
#include "planners/core/parameter_table.h"

namespace replan::planners {
namespace {

constexpr std::size_t start_side = 0;
constexpr std::size_t goal_side = 1;

// The fitness of a node grown from `from` towards `target` that ended at `node` (see the
// header): how far its insertion kept to one side on each axis, scaled by the share of the
// way it went.
double fitness_of(const BranchCounts& counts, geometry::Point from, geometry::Point node, geometry::Point target) {
  const int imbalance = std::abs(counts.lower[0] - counts.upper[0]) + std::abs(counts.lower[1] - counts.upper[1]);
  return imbalance * (distance(from, node) / distance(from, target));
}

}  // namespace

Ret::GrowingTree::GrowingTree(geometry::Point root, const PlannerSetup& setup)
    : tree(root, setup.nearest_neighbors, setup.lookups) {
  insertions.insert(root);
}

Ret::Search::Search(geometry::Point robot, geometry::Point goal_point, const PlannerSetup& setup)
    : trees{GrowingTree(robot, setup), GrowingTree(goal_point, setup)}, goal(goal_point) {}

std::vector<geometry::Point> Ret::Search::path() const {
  std::vector<geometry::Point> points = trees[start_side].tree.branch((*joint)[start_side]);
  std::reverse(points.begin(), points.end());
  const std::vector<geometry::Point> to_goal = trees[goal_side].tree.branch((*joint)[goal_side]);
  // Both branches hold the joining configuration; keep it once.
  points.insert(points.end(), to_goal.begin() + 1, to_goal.end());
  return points;
}

Ret::Ret(PlannerSetup setup, const RetParameters& parameters) : setup_(std::move(setup)), parameters_(parameters) {}

void Ret::plan(const PlanningContext& context, const Budget& budget) {
  if (!path_.empty()) {
    if (path_.is_free(context.known)) return;
    path_.clear();
  }
  if (populations_.empty()) {
    const geometry::Box& bounds = context.known.map_bounds();
    PopulationSettings settings;
    settings.size = parameters_.population_size;
    settings.elite_fraction = parameters_.elite_fraction;
    settings.mutation_scale = parameters_.mutation_scale * std::max(bounds.width(), bounds.height());
    for (int side = 0; side < 2; ++side) populations_.emplace_back(settings, context.known, setup_.random);
  }
  while (!budget.exhausted()) {
    if (!search_) {
      search_.emplace(context.robot, context.goal, setup_);
      ++restarts_;
    }
    if (!iterate(context.known)) continue;
    Path found(search_->path());
    search_.reset();
    if (found.is_free(context.known)) {
      path_ = std::move(found);
      return;
    }
  }
}

bool Ret::iterate(const geometry::CollisionChecker& known) {
  Search& search = *search_;
  const std::size_t giver = search.iterations % 2;
  const bool from_population = search.iterations > 0;
  ++search.iterations;
  const geometry::Point target = from_population ? populations_[giver].next(known, setup_.random) : search.goal;
  std::array<Extension, 2> extensions;
  for (std::size_t side = 0; side < 2; ++side) {
    GrowingTree& growing = search.trees[side];
    const std::size_t nodes_before = growing.tree.id_bound();
    extensions[side] = extend(growing.tree, target, known);
    double fitness = 0;
    if (growing.tree.id_bound() > nodes_before) {
      const std::size_t node = extensions[side].node;
      fitness = fitness_of(growing.insertions.insert(growing.tree.point(node)),
                           growing.tree.point(growing.tree.parent(node)), growing.tree.point(node), target);
    }
    if (from_population && side == giver) populations_[giver].reward(fitness);
  }
  if (extensions[start_side].result == ExtendResult::reached && extensions[goal_side].result == ExtendResult::reached) {
    search.joint = {extensions[start_side].node, extensions[goal_side].node};
  }
  return search.joint.has_value();
}

void Ret::append_tree_edges(std::vector<geometry::Segment>& out) const {
  if (!search_) return;
  for (const GrowingTree& growing : search_->trees) growing.tree.append_edges(out);
}

namespace {

const ParameterTable<RetParameters>& ret_parameter_table() {
  using Table = ParameterTable<RetParameters>;
  static const Table table({
      Table::integer(
          "population_size", 2, 1000, [](auto& s) -> auto& { return s.population_size; },
          "individuals in each tree's population; the thesis gives no value, and 20 was measured here: on the "
          "thesis's dynamic maps 10, 20 and 50 did about as well, 20 reaching the goal soonest on map 1"),
      Table::number(
          "elite_fraction", 0.1, 0.9, [](auto& s) -> auto& { return s.elite_fraction; },
          "share of each generation that survives unchanged, the fittest first; 0.5, the paper's 50% elitism, "
          "which balances exploration and exploitation (thesis §2.6)"),
      Table::number(
          "mutation_scale", 0.001, 1, [](auto& s) -> auto& { return s.mutation_scale; },
          "largest move of a mutated copy on each axis, as a fraction of the map's larger side; the thesis gives "
          "no mutation, and 0.2 did best of 0.05, 0.1, 0.2, 0.3 and 0.5 on its dynamic maps here: smaller scales let "
          "the populations settle and slow the searches down"),
  });
  return table;
}

}  // namespace

PlannerDescription ret_description() {
  return {"ret",
          "Martin, Wright and Sheppard's rapidly exploring evolutionary tree: the thesis's two-tree RRT grown towards "
          "evolving populations of sampling biases, rewarded by the kd-tree insertion of the nodes they grow; "
          "replans when the path is blocked, keeping the populations",
          ret_parameter_table().declarations(), planner_factory<Ret>(ret_parameter_table())};
}

}  // namespace replan::planners
