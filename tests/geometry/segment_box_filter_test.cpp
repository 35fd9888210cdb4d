// The batched segment-against-box test (exact::SegmentBoxTest) against the exact rational
// oracle: hand-worked degenerate cases, and random ones aimed at corners and edges, where a
// floating-point filter that trusted its determinants would err.
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "geometry/exact/exact_segment_box.h"
#include "support/exact_oracle.h"
#include "support/segment_cases.h"

using namespace replan::geometry;

namespace {

bool oracle_meets(const Segment& s, const Box& box) {
  return replan::testing::exact_entry(s, replan::testing::exact_inflate(box, 0)).has_value();
}

}  // namespace

TEST_CASE("the batched segment-box test: touching corners, edges and zero length are hits", "[segment-box][oracle]") {
  const Box box{{10, 10}, {20, 20}};
  struct Case {
    Segment segment;
    bool meets;
  };
  const std::vector<Case> cases{
      {{{0, 0}, {10, 10}}, true},    // ends on a corner
      {{{15, 25}, {25, 15}}, true},  // x + y = 40 touches only (20, 20)
      {{{15, 25.000000001}, {25, 15.000000001}}, false},
      {{{5, 10}, {30, 10}}, true},  // along the top edge
      {{{20, 0}, {20, 30}}, true},  // along the right edge
      {{{20.000000000000004, 0}, {20.000000000000004, 30}}, false},
      {{{5, 15}, {10, 15}}, true},    // ends on the left edge
      {{{15, 15}, {15, 15}}, true},   // zero length inside
      {{{20, 20}, {20, 20}}, true},   // zero length on the corner
      {{{21, 21}, {21, 21}}, false},  // zero length outside
      {{{0, 30}, {30, 0}}, true},     // through the box
      {{{0, 21}, {9, 30}}, false},    // beside a corner, within the bounding boxes' overlap
      {{{21, 5}, {21, 50}}, false},
  };
  for (const Case& c : cases) {
    INFO(c.segment.source.x << " " << c.segment.source.y << " -> " << c.segment.target.x << " " << c.segment.target.y);
    REQUIRE(oracle_meets(c.segment, box) == c.meets);  // the hand-worked answer is the oracle's
    CHECK(exact::SegmentBoxTest(c.segment)(box) == c.meets);
  }
}

TEST_CASE("the batched segment-box test agrees with the oracle on grazing and degenerate segments",
          "[segment-box][oracle]") {
  std::size_t wrong = 0;
  SECTION("through a corner of a box whose sides have no exact decimal, ends mirrored and rounded") {
    const Box box{{0.1, 0.2}, {0.7, 0.9}};
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> offset(-3, 3);
    for (int i = 0; i < 20000; ++i) {
      const Point corner = i % 2 ? box.min : Point{box.max.x, box.min.y};
      const Point p{corner.x + offset(random), corner.y + offset(random)};
      const Segment s{p, {2 * corner.x - p.x, 2 * corner.y - p.y}};
      wrong += exact::SegmentBoxTest(s)(box) != oracle_meets(s, box);
    }
  }
  SECTION("segments aimed at the corners and edges of many boxes, each against every box") {
    std::mt19937_64 random(9);
    std::uniform_real_distribution<double> place(0, 100), size(0.1, 20);
    std::vector<Box> boxes;
    for (int i = 0; i < 40; ++i) {
      const double x = place(random), y = place(random);
      boxes.push_back({{x, y}, {x + size(random), y + size(random)}});
    }
    replan::testing::SegmentCases cases({{-5, -5}, {125, 125}}, boxes, 4);
    for (int i = 0; i < 3000; ++i) {
      const Segment s = cases.next();
      const exact::SegmentBoxTest meets(s);
      for (const Box& box : boxes) wrong += meets(box) != oracle_meets(s, box);
    }
  }
  CHECK(wrong == 0);
}
