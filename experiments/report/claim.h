// A qualitative claim of the thesis in a checkable form: which planners it compares, by
// what, in which of its settings, and what it says of them. Claims are data
// (data/reference/claims.toml, read by claims_reader.h); claims_evaluation.h decides them
// on the runs of an experiment.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace replan::experiments {

// What a claim compares: each is a mean (or a deviation) over runs of one planner in one
// setting. time and time_std are over the runs that reached the goal, the others over
// every run that finished, as in the thesis's tables.
enum class ClaimMetric { time, time_std, collision_checks, lookups, success_rate, success_without_contact_rate };

// What it says of the ratio of that statistic, a over b (or, for drop, a in a setting
// over a in the baseline setting):
//   less: the ratio's 95 % interval lies below `threshold`;
//   greater: it lies above `threshold`;
//   ratio: it overlaps [ratio - tolerance, ratio + tolerance];
//   drop: it lies below `threshold` (a's statistic fell from the baseline).
enum class ClaimKind { less, greater, ratio, drop };

struct Claim {
  std::string id;
  std::string section;   // of the thesis: "4.3.1", "5"
  std::string words;     // quoted from it
  std::size_t line = 0;  // of its entry in the claims file
  ClaimMetric metric = ClaimMetric::time;
  ClaimKind kind = ClaimKind::less;
  std::vector<std::string> a;  // planners the claim is about
  std::vector<std::string> b;  // planners they are compared with; empty for drop
  // a[i] against b[i] only, instead of every a against every b.
  bool matched = false;
  // Scenarios: each is decided on its own, unless pooled, when the runs of all of them are
  // one comparison (pairs keyed by scenario and run).
  std::vector<std::string> settings;
  bool pooled = false;
  std::optional<std::string> baseline;  // drop: the setting a's statistic falls from
  double threshold = 1;                 // less, greater, drop
  double ratio = 1;                     // ratio
  double tolerance = 0;                 // ratio
};

// The names claims files use: "time", "time_std", "collision_checks", "lookups",
// "success_rate", "success_without_contact_rate"; "less", "greater", "ratio", "drop". nullopt for another name.
std::string metric_name(ClaimMetric metric);
std::string kind_name(ClaimKind kind);
std::optional<ClaimMetric> metric_named(std::string_view name);
std::optional<ClaimKind> kind_named(std::string_view name);

}  // namespace replan::experiments
