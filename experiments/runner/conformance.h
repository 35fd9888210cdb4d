// The checks every planner must pass, whatever it does inside: its defaults lie in their
// declared ranges; on both thesis maps, still, every path it offers to the goal is free
// and runs from the start; the same (scenario, planner, run) gives the same record; in
// work mode no tick spends more than the scenario's work per tick; and closed-loop runs
// among moving and appearing obstacles end with a record. `replan conform` and the
// test over the whole catalogue run the same checks.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/exact/primitives.h"
#include "planners/core/planner_description.h"

namespace replan::experiments {

struct ConformanceCheck {
  std::string name;  // "defaults", "static-paths", "deterministic", "work-per-tick", "closed-loop"
  bool passed = false;
  std::string detail;  // one line: what was measured, or the first violation
};

// A path a planner offered to the goal in the static check, for re-checking by other means.
struct OfferedPath {
  std::filesystem::path scenario_file;
  int seed = 0;
  std::vector<geometry::Point> waypoints;
};

struct ConformanceResult {
  std::vector<ConformanceCheck> checks;  // in the order above
  std::vector<OfferedPath> offered_paths;
  bool passed() const;
};

// `scenarios` is the folder of the bundled scenario files (data/scenarios): static-map1,
// static-map2, dynamic-map1 and partially-known-map1 are read from it. A planner that
// throws fails the check it threw in. The closed-loop runs are each done in a child
// process, as `replan experiment` does them, so a crash or a hang there fails a check;
// the static check plans in this process. Throws ScenarioError (or MapError) when a
// scenario file cannot be read. Call from a single-threaded process (it forks).
ConformanceResult check_conformance(const planners::PlannerDescription& planner,
                                    const std::filesystem::path& scenarios);

}  // namespace replan::experiments
