#include "planners/epn/epn_obstacle_boxes.h"

#include <catch2/catch.hpp>
#include <vector>

#include "geometry/base/random.h"

using replan::Random;
using namespace replan::geometry;
using namespace replan::planners;

namespace {

struct Placed {
  ObstacleId id;
  Box box;
  bool static_obstacle;
};

Box random_box(Random& random) {
  const double x = random.uniform(0, 90), y = random.uniform(0, 90);
  return {{x, y}, {x + random.uniform(0.5, 10), y + random.uniform(0.5, 10)}};
}

}  // namespace

// Truth by enumeration of what was placed: an id one obstacle carries has its box, one
// that none or several carry has none.
TEST_CASE("obstacle boxes by id answer for the ids one obstacle carries", "[epn]") {
  Random random(7);
  for (int trial = 0; trial < 20; ++trial) {
    CollisionChecker known(Box{{0, 0}, {100, 100}}, 0);  // a point robot: the boxes as placed
    std::vector<Placed> placed;
    const int statics = 1 + static_cast<int>(random.below(30));
    for (int i = 0; i < statics; ++i) {
      // Ids drawn from a small range, so some repeat and some are missing.
      const auto id = static_cast<ObstacleId>(random.below(40));
      placed.push_back({id, random_box(random), true});
      known.add_static(Obstacle{id, placed.back().box});
    }
    const int movings = static_cast<int>(random.below(10));
    for (int i = 0; i < movings; ++i) {
      const auto id = static_cast<ObstacleId>(30 + random.below(20));
      const Box box = random_box(random);
      known.set_moving(id, box);
      bool moved = false;  // setting an id again moves that obstacle
      for (Placed& earlier : placed) {
        if (!earlier.static_obstacle && earlier.id == id) {
          earlier.box = box;
          moved = true;
        }
      }
      if (!moved) placed.push_back({id, box, false});
    }
    EpnObstacleBoxes boxes;
    boxes.file(known);
    for (ObstacleId id = 0; id < 60; ++id) {
      std::vector<Placed> carrying;
      for (const Placed& p : placed) {
        if (p.id == id) carrying.push_back(p);
      }
      const std::optional<FiledBox> found = boxes.find(id);
      INFO("trial " << trial << ", id " << id << ", obstacles carrying it " << carrying.size());
      REQUIRE(found.has_value() == (carrying.size() == 1));
      if (!found) continue;
      CHECK(found->box == carrying.front().box);
      CHECK(found->static_obstacle == carrying.front().static_obstacle);
    }
  }
}

TEST_CASE("obstacle boxes by id follow a moving obstacle once filed again, and leave sparse ids alone", "[epn]") {
  CollisionChecker known(Box{{0, 0}, {100, 100}}, 0);
  known.add_static(Obstacle{0, Box{{10, 10}, {20, 20}}});
  known.set_moving(1, Box{{50, 50}, {52, 52}});
  EpnObstacleBoxes boxes;
  boxes.file(known);
  known.set_moving(1, Box{{60, 50}, {62, 52}});
  boxes.file(known);
  REQUIRE(boxes.find(1));
  CHECK(boxes.find(1)->box == Box{{60, 50}, {62, 52}});
  CHECK_FALSE(boxes.find(1)->static_obstacle);

  known.add_static(Obstacle{1000000, Box{{30, 30}, {40, 40}}});
  boxes.file(known);
  CHECK_FALSE(boxes.find(1000000));
  CHECK_FALSE(boxes.find(0));
}
