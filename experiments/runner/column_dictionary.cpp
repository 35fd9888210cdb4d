#include "experiments/runner/column_dictionary.h"

#include <fstream>
#include <stdexcept>

namespace replan::experiments {

const std::vector<ColumnEntry>& runs_file_dictionary() {
  static const std::vector<ColumnEntry> columns{
      {"scenario", "", "the scenario's name (a sweep's scenarios are BASE-N)"},
      {"planner", "", "the planner's name, as `replan list-planners` gives it"},
      {"run", "", "the run index; with the scenario and its seed it fixes every random choice"},
      {"seed", "", "the scenario's base seed; the world's and the planner's streams derive from it and the run"},
      {"success", "true/false", "the robot reached the goal before the cutoff (the thesis's S.R.)"},
      {"success_without_contact", "true/false", "reached the goal and never touched an obstacle"},
      {"time_to_goal", "simulated seconds", "when the robot reached the goal; empty when it did not"},
      {"collision_checks", "count", "the planner's collision checks against what it knew (the thesis's C.C.)"},
      {"lookups", "count", "the planner's nearest-neighbour look-ups (the thesis's N.N.)"},
      {"path_length", "map units", "length of the path the robot drove"},
      {"planning_cpu_seconds", "CPU seconds (real, measured)",
       "CPU time of the planner's thread in all its planning calls; varies from machine to machine", true},
      {"stalled_seconds", "simulated seconds", "time the robot stood still short of the goal"},
      {"restarts", "count", "times the planner threw its search away and began afresh"},
      {"contacts", "count", "times the robot began touching an obstacle of the true world"},
      {"first_contact_time", "simulated seconds", "when the first contact began; empty without contact"},
      {"min_clearance", "map units",
       "least distance between the robot's square and any obstacle at the ends of ticks (0 when touching); empty "
       "in a world without obstacles"},
      {"ticks", "count", "ticks simulated (a tick is the scenario's tick_seconds, 0.05 s by default)"},
      {"peak_rss_mib", "MiB (real, measured)",
       "peak resident memory of the run's own process, its heap on 2 MiB pages where the machine allows; "
       "varies from machine to machine; empty for a failed run",
       true},
      {"status", "",
       "ok, or why the run has no measurements: `error: ` and what it threw, `crashed: ` and the signal, "
       "`timeout: ` and the limit"},
      {"cells_walked", "count",
       "grid cells (static and moving grids) the planner's collision checks read: the primitive work behind C.C.; "
       "empty in rows of a replan that did not count it"},
      {"static_rectangles_tested", "count",
       "inflated static rectangles the planner's collision checks tested (a rectangle filed in several cells a "
       "segment crosses, once per cell)"},
      {"moving_rectangles_tested", "count", "inflated moving squares the planner's collision checks tested"},
      {"points_visited", "count",
       "stored points whose distance to the query the planner's look-ups computed: the primitive work behind N.N."},
  };
  return columns;
}

void write_column_dictionary(const std::filesystem::path& folder, const std::vector<DictionarySection>& sections) {
  const std::filesystem::path file = folder / "COLUMNS.md";
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "# Columns of the files in this folder\n\n"
      << "Empty cells are values that were not measured or are undefined, never 0. Simulated seconds are the "
         "world's clock (ticks times the tick length); CPU seconds are measured on the machine that ran.\n";
  for (const DictionarySection& section : sections) {
    out << "\n## " << section.file << "\n\n"
        << section.description << "\n\n| column | unit | meaning |\n| --- | --- | --- |\n";
    for (const ColumnEntry& column : *section.columns) {
      out << "| `" << column.name << "` | " << column.unit << " | " << column.meaning << " |\n";
    }
  }
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace replan::experiments
