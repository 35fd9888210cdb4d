// The moving obstacles' grid against the exact rational oracle while hundreds of them
// move, jump across the map, leave it and are erased.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "geometry/collision/collision_checker.h"
#include "support/exact_oracle.h"
#include "support/segment_cases.h"

using namespace replan::geometry;
using replan::testing::ExactBox;

namespace {

struct Disagreements {
  std::size_t points = 0, segments = 0, contacts = 0;
};

// Every answer of the checker's moving set against the oracle over `boxes` (inflated exactly).
Disagreements compare(const CollisionChecker& checker, const std::vector<ExactBox>& boxes, std::uint64_t seed) {
  std::vector<Box> inflated;
  for (const IndexedBox& b : checker.moving_obstacles().boxes()) inflated.push_back(b.box);
  replan::testing::SegmentCases cases({{-20, -20}, {820, 620}}, inflated, seed);
  Disagreements wrong;
  for (int i = 0; i < 3000; ++i) {
    const Segment s = cases.next();
    std::optional<mpq_class> first_entry;
    for (const ExactBox& b : boxes) {
      const auto entry = replan::testing::exact_entry(s, b);
      if (entry && (!first_entry || *entry < *first_entry)) first_entry = entry;
    }
    const MovingObstacleSet& moving = checker.moving_obstacles();
    CollisionWork work;
    if (moving.is_free(s, work) != !first_entry) ++wrong.segments;
    const bool point_free = std::none_of(boxes.begin(), boxes.end(), [&](const ExactBox& b) {
      return replan::testing::exact_entry({s.source, s.source}, b).has_value();
    });
    if (moving.is_free(s.source, work) != point_free) ++wrong.points;
    const auto contact = moving.first_contact(s, work);
    if (contact.has_value() != first_entry.has_value()) {
      ++wrong.contacts;
    } else if (contact) {
      // The obstacle named must be met, at the least entry (up to the rounding of ties).
      const auto named =
          std::find_if(boxes.begin(), boxes.end(), [&](const ExactBox& b) { return b.id == contact->obstacle; });
      const auto entry = replan::testing::exact_entry(s, *named);
      if (!entry || abs(*entry - *first_entry) > mpq_class(1, 1000000000)) ++wrong.contacts;
    }
  }
  return wrong;
}

}  // namespace

TEST_CASE("moving obstacles agree with the exact oracle as they move, leave the map and are erased",
          "[collision][oracle]") {
  constexpr double half_size = 5;
  CollisionChecker checker({{0, 0}, {800, 600}}, half_size, 16);
  std::mt19937_64 random(21);
  // Eighths of a unit, so that inflation by 5 is exact and the oracle's boxes are the checker's.
  const auto eighths = [&](double low, double high) {
    return std::round(std::uniform_real_distribution<double>(low, high)(random) * 8) / 8;
  };
  std::vector<Box> footprints;
  std::vector<ObstacleId> ids;
  for (ObstacleId id = 0; id < 400; ++id) {
    const double x = eighths(-30, 830), y = eighths(-30, 630), w = eighths(0, 40), h = eighths(0, 10);
    footprints.push_back(id % 2 ? Box{{x, y}, {x + h, y + w}} : Box{{x, y}, {x + w, y + h}});
    ids.push_back(1000 + 3 * id);  // ids unrelated to slots
    checker.set_moving(ids.back(), footprints.back());
  }
  const auto check_against_oracle = [&](std::uint64_t seed) {
    std::vector<ExactBox> exact;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      exact.push_back(replan::testing::exact_inflate(footprints[i], half_size, ids[i]));
    }
    const Disagreements wrong = compare(checker, exact, seed);
    CHECK(wrong.points == 0);
    CHECK(wrong.segments == 0);
    CHECK(wrong.contacts == 0);
  };
  check_against_oracle(100);
  for (int round = 0; round < 4; ++round) {
    INFO("round " << round);
    // Small steps mostly (same cells or neighbours), some jumps across the map.
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const double dx = i % 10 == 0 ? eighths(-400, 400) : eighths(-8, 8);
      const double dy = i % 10 == 0 ? eighths(-300, 300) : eighths(-8, 8);
      Box& b = footprints[i];
      b = {{b.min.x + dx, b.min.y + dy}, {b.max.x + dx, b.max.y + dy}};
      checker.set_moving(ids[i], b);
    }
    check_against_oracle(101 + static_cast<std::uint64_t>(round));
    for (int k = 0; k < 20; ++k) {
      const std::size_t gone = std::uniform_int_distribution<std::size_t>(0, ids.size() - 1)(random);
      checker.remove_moving(ids[gone]);
      ids.erase(ids.begin() + static_cast<std::ptrdiff_t>(gone));
      footprints.erase(footprints.begin() + static_cast<std::ptrdiff_t>(gone));
    }
  }
  check_against_oracle(200);
  // Planners iterate the boxes: they stay in the order first set, erased ones left out.
  std::vector<ObstacleId> listed;
  for (const IndexedBox& b : checker.moving_obstacles().boxes()) listed.push_back(b.id);
  CHECK(listed == ids);
}
