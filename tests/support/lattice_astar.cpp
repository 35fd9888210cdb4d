#include "support/lattice_astar.h"

#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace replan::testing {

double lattice_astar_cost(const geometry::CollisionChecker& known, double cell_size, geometry::Point robot,
                          geometry::Point goal) {
  using planners::Lattice;
  Lattice lattice(known.map_bounds(), cell_size, geometry::ObstacleScope::static_and_moving, robot, goal);
  std::vector<double> cost(lattice.vertex_count(), Lattice::unreachable);
  std::vector<bool> closed(lattice.vertex_count(), false);
  using Entry = std::pair<double, Lattice::Vertex>;  // (cost + heuristic, vertex)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto heuristic = [&](Lattice::Vertex v) { return geometry::distance(lattice.point(v), goal); };
  cost[lattice.robot()] = 0;
  open.push({heuristic(lattice.robot()), lattice.robot()});
  std::vector<Lattice::Vertex> neighbours;
  while (!open.empty()) {
    const Lattice::Vertex u = open.top().second;
    open.pop();
    if (closed[u]) continue;
    if (u == lattice.goal()) return cost[u];
    closed[u] = true;
    lattice.neighbours(u, neighbours);
    for (const Lattice::Vertex v : neighbours) {
      if (closed[v]) continue;
      const double through = cost[u] + lattice.cost(u, v, known);
      if (through < cost[v]) {
        cost[v] = through;
        open.push({through + heuristic(v), v});
      }
    }
  }
  return Lattice::unreachable;
}

}  // namespace replan::testing
