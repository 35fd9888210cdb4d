// One run's measurements: a row of runs.csv and the JSON object `replan run` prints.
// Values that were not measured (time to goal of a failed run) are empty, never 0.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace replan::experiments {

struct RunRecord {
  std::string scenario;
  std::string planner;
  int run = 0;
  std::uint64_t seed = 0;  // the scenario's base seed; the streams derive from it and the run
  bool success = false;    // reached the goal before the cutoff (the thesis's S.R.)
  bool success_without_contact = false;
  std::optional<double> time_to_goal;  // simulated seconds
  std::uint64_t collision_checks = 0;  // the planner's, against what it knows (C.C.)
  std::uint64_t lookups = 0;           // nearest-neighbour look-ups (N.N.)
  double path_length = 0;              // driven, map units
  double planning_cpu_seconds = 0;
  double stalled_seconds = 0;  // simulated time the robot stood still short of the goal
  std::uint64_t restarts = 0;
  std::uint64_t contacts = 0;
  std::optional<double> first_contact_time;
  std::optional<double> min_clearance;  // empty when the world has no obstacle
  std::uint64_t ticks = 0;
  // Peak resident memory of the process the run had to itself, MiB; empty without one
  // (`replan run` simulates in its own process, whose memory is not the run's alone).
  std::optional<double> peak_rss_mib;
  // The primitive work behind C.C. and N.N. (geometry/collision/collision_work.h and
  // LookupCounter): grid cells read, static and moving rectangles tested, points whose
  // distance a look-up computed. Empty in the rows of a replan that did not count them.
  std::optional<std::uint64_t> cells_walked;
  std::optional<std::uint64_t> static_rectangles_tested;
  std::optional<std::uint64_t> moving_rectangles_tested;
  std::optional<std::uint64_t> points_visited;

  friend bool operator==(const RunRecord&, const RunRecord&) = default;
};

// Column names, in order, and the values as text (empty for unmeasured). The primitive
// work's columns come last, after peak_rss_mib: runs.csv puts its status between them.
const std::vector<std::string>& run_record_columns();
const std::vector<std::string>& primitive_work_columns();
std::vector<std::string> run_record_values(const RunRecord& record);

}  // namespace replan::experiments
