// The OMPL index's counts against a distance function that counts its own calls: every
// query is one look-up, and the points it visits are exactly the distances computed while
// it runs, none of those GNAT computes while filing points.
#include "planners/ompl/counting_nearest_neighbors.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

using replan::planners::ompl_bridge::CountingGnat;
using replan::planners::ompl_bridge::LookupCounterSlot;

TEST_CASE("OMPL's index counts look-ups and the points a query visits, not those it files", "[ompl][nearest]") {
  replan::geometry::LookupCounter counter;
  const LookupCounterSlot slot(counter);
  CountingGnat<double> index;
  std::uint64_t distances = 0;
  index.setDistanceFunction([&distances](const double& a, const double& b) {
    ++distances;
    return std::abs(a - b);
  });
  for (int i = 0; i < 500; ++i) index.add(0.5 * i);
  CHECK(counter.lookups == 0);
  CHECK(counter.points_visited == 0);  // filing 500 points measured distances, none counted

  std::uint64_t queried = 0;
  for (const double query : {41.3, 0.0, 240.2, 123.45}) {
    const std::uint64_t before = distances;
    CHECK(index.nearest(query) == Approx(std::round(2 * query) / 2));
    queried += distances - before;
  }
  std::vector<double> neighbors;
  std::uint64_t before = distances;
  index.nearestK(100.1, 3, neighbors);
  queried += distances - before;
  CHECK(neighbors.size() == 3);
  before = distances;
  index.nearestR(10.0, 1.0, neighbors);
  queried += distances - before;
  CHECK(neighbors.size() == 5);  // 9, 9.5, 10, 10.5, 11

  CHECK(counter.lookups == 6);
  CHECK(queried > 0);
  CHECK(counter.points_visited == queried);
}
