// `ret`: the Rapidly Exploring Evolutionary Tree of S.R. Martin, S.E. Wright and J.W.
// Sheppard, "Offline and online evolutionary bi-directional RRT algorithms for efficient
// re-planning in dynamic environments", IEEE CASE 2007, pp. 1131-1136 [MWS07] (thesis §2.6).
//
// Two trees, rooted at the robot and at the goal, grow towards configurations drawn from
// evolving populations of sampling biases (ret_population.h) instead of uniform samples. An
// individual's fitness is read from the insertion of the node it grew into a balanced
// kd-tree of its tree's nodes (ret_kd_tree.h), so that the populations come to favour nodes
// created away from the centre of their tree, as the paper intends. The path is kept while
// it is free; when it is blocked, new trees grow from the robot and the goal while the
// populations, bred over every earlier search, carry on: reusing them is the method's point.
//
// Where this follows the thesis rather than the paper, or decides what neither says:
// - The thesis's RRT variant (§4.2): each iteration extends both trees towards the same
//   configuration with the midpoint EXTEND, and they are joined when both reach it. The
//   genotype is "a single robot configuration for each tree": each tree has a population,
//   the two take turns to give the configuration, and only the giving tree's new node
//   rewards it.
// - A search's first configuration is the goal, as in bidirectional_rrt.h, so that a
//   straight free path is found at once.
// - The fitness: the thesis says only that it "is related to the number of left and right
//   branches traversed during the insertion" and prefers "nodes created away from the center
//   of the tree". Here it is |lower - upper| branches summed over the two split axes: a node
//   beyond its tree's extent on one side goes that way at every split on that axis, a node
//   in the middle alternates. Counting per axis keeps nodes low on one axis and high on the
//   other (two of the four corners) from scoring zero. An extension that adds no node
//   scores 0, as in algorithm ExtendToTarget.
// - The fitness is scaled by the share of the way to the configuration that the extension
//   went (1 when it reached it). The midpoint rule is the thesis's, not the paper's; with it,
//   a configuration behind a wall adds a node half as far from the wall at each retry,
//   always on its tree's edge, and unscaled fitness let the populations settle on walls
//   (with mutation scale 0.05, 80 and 89 of 100 static runs on the thesis's maps found a
//   path in the acceptance budget, against 99 and 100 scaled).
// - The thesis's ExtendToTarget replaces the non-elite with random states; here each is a
//   mutated copy of an elite (ret_population.h), so that the populations gather where the
//   trees grow well. What scored 0 is neither kept nor copied but drawn afresh, as the
//   thesis's RandomState: a population whose every individual fails would otherwise only
//   drift. The first generation is uniform.
// - Neither the thesis nor its account of the paper gives a population size or a mutation;
//   the defaults were measured on the thesis's dynamic maps.
// - The robot waits while the trees are apart (the thesis's -noadv). A search spans ticks
//   while obstacles move, so the joined path is checked against what is known now; if it is
//   blocked, a new search starts in the same tick.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "planners/core/planner.h"
#include "planners/core/planner_description.h"
#include "planners/core/rrt_tree.h"
#include "planners/ret/ret_kd_tree.h"
#include "planners/ret/ret_population.h"

namespace replan::planners {

struct RetParameters {
  std::size_t population_size = 20;
  double elite_fraction = 0.5;
  double mutation_scale = 0.2;  // a fraction of the map's larger side
};

class Ret final : public Planner {
 public:
  Ret(PlannerSetup setup, const RetParameters& parameters);

  void plan(const PlanningContext& context, const Budget& budget) override;
  bool may_advance() const override { return path_.size() > 1; }
  void append_tree_edges(std::vector<geometry::Segment>& out) const override;

  // The start tree's population, then the goal tree's, bred over every search so far;
  // empty before the first plan().
  const std::vector<BiasPopulation>& populations() const { return populations_; }

 private:
  // A search tree with the kd-tree of its nodes that the fitness reads.
  struct GrowingTree {
    GrowingTree(geometry::Point root, const PlannerSetup& setup);
    RrtTree tree;
    BranchCountingKdTree insertions;
  };

  struct Search {
    Search(geometry::Point robot, geometry::Point goal, const PlannerSetup& setup);
    // Robot to goal through the joining configuration; only once joined.
    std::vector<geometry::Point> path() const;

    std::array<GrowingTree, 2> trees;  // rooted at the robot, at the goal
    geometry::Point goal;
    std::size_t iterations = 0;
    std::optional<std::array<std::size_t, 2>> joint;  // the node of each tree at the joint
  };

  // One iteration of the search; true once the trees are joined.
  bool iterate(const geometry::CollisionChecker& known);

  PlannerSetup setup_;
  RetParameters parameters_;
  std::vector<BiasPopulation> populations_;
  std::optional<Search> search_;
};

PlannerDescription ret_description();

}  // namespace replan::planners
