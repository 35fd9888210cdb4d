// The thesis's published numbers (data/reference/) beside a report's scenarios: which
// scenario is which of the thesis's settings, and which of our planners is which of its.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace replan::experiments {

struct ThesisRow {
  std::string thesis_planner;          // as the thesis names it: "Multi-stage"
  std::string planner;                 // ours: "multistage"
  std::optional<double> success_rate;  // percent
  std::optional<double> collision_checks;
  std::optional<double> lookups;
  std::optional<double> time_mean;
  std::optional<double> time_std;
};

struct ThesisResults {
  std::string source;        // where the numbers are printed: "table 4.1 (dynamic environment, map 1)"
  bool approximate = false;  // read off a figure
  int map = 0;               // the thesis's map 1 or 2
  std::vector<ThesisRow> rows;
};

// Our planner's name for one of the thesis's ("Multi-stage" -> "multistage"); nullopt for
// a name the thesis does not use.
std::optional<std::string> planner_for_thesis_name(std::string_view thesis_planner);
// Whether one of our planners is one of the six the thesis compares ("drrt-adv": yes).
bool is_thesis_planner(std::string_view planner);

class ThesisReference {
 public:
  // Reads thesis.csv and thesis-sweep.csv of the folder; throws std::runtime_error naming
  // the file and line of a malformed one.
  explicit ThesisReference(const std::filesystem::path& folder);

  // The thesis's results for the setting a scenario reproduces (dynamic-map1 is table
  // 4.1, sweep-moving-map1-40 the figures' 40 moving obstacles), if any.
  std::optional<ThesisResults> for_scenario(const std::string& scenario) const;

 private:
  struct Entry {
    std::string setting;
    int map = 0;
    std::optional<int> moving_obstacles;  // the sweep's
    ThesisRow row;
  };
  std::vector<Entry> entries_;
};

}  // namespace replan::experiments
