#include "experiments/sim/wall_clock_overrun.h"

#include <catch2/catch.hpp>

using replan::experiments::stall_after_planning;

TEST_CASE("wall-clock planning: a plan within its tick costs nothing", "[overrun]") {
  for (const double seconds : {0.0, 0.01, 0.049, 0.05}) {
    CAPTURE(seconds);
    CHECK(stall_after_planning(seconds, 0.05).moves_this_tick);
    CHECK(stall_after_planning(seconds, 0.05).further_ticks == 0);
  }
}

TEST_CASE("wall-clock planning: a plan spanning n ticks keeps the robot still for n - 1", "[overrun]") {
  // Hand-worked with a tick of 1/4 s (exact in binary): a plan of s seconds spans
  // ceil(4 s) ticks; the robot waits in all but the last.
  struct Case {
    double seconds;
    std::uint64_t still_ticks;
  };
  for (const Case c : {Case{0.3, 1}, Case{0.5, 1}, Case{0.5001, 2}, Case{0.75, 2}, Case{1.0, 3}, Case{2.6, 10}}) {
    CAPTURE(c.seconds);
    const auto stall = stall_after_planning(c.seconds, 0.25);
    CHECK_FALSE(stall.moves_this_tick);
    CHECK(1 + stall.further_ticks == c.still_ticks);
  }
}
