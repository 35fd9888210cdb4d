#include "experiments/sim/run_record.h"

#include "geometry/base/number_text.h"

namespace replan::experiments {
namespace {

std::string optional_number(const std::optional<double>& value) { return value ? number_text(*value) : std::string(); }

std::string optional_count(const std::optional<std::uint64_t>& value) {
  return value ? std::to_string(*value) : std::string();
}

std::string boolean(bool value) { return value ? "true" : "false"; }

}  // namespace

const std::vector<std::string>& run_record_columns() {
  static const std::vector<std::string> columns{"scenario",
                                                "planner",
                                                "run",
                                                "seed",
                                                "success",
                                                "success_without_contact",
                                                "time_to_goal",
                                                "collision_checks",
                                                "lookups",
                                                "path_length",
                                                "planning_cpu_seconds",
                                                "stalled_seconds",
                                                "restarts",
                                                "contacts",
                                                "first_contact_time",
                                                "min_clearance",
                                                "ticks",
                                                "peak_rss_mib",
                                                "cells_walked",
                                                "static_rectangles_tested",
                                                "moving_rectangles_tested",
                                                "points_visited"};
  return columns;
}

const std::vector<std::string>& primitive_work_columns() {
  static const std::vector<std::string> columns(run_record_columns().end() - 4, run_record_columns().end());
  return columns;
}

std::vector<std::string> run_record_values(const RunRecord& record) {
  return {record.scenario,
          record.planner,
          std::to_string(record.run),
          std::to_string(record.seed),
          boolean(record.success),
          boolean(record.success_without_contact),
          optional_number(record.time_to_goal),
          std::to_string(record.collision_checks),
          std::to_string(record.lookups),
          number_text(record.path_length),
          number_text(record.planning_cpu_seconds),
          number_text(record.stalled_seconds),
          std::to_string(record.restarts),
          std::to_string(record.contacts),
          optional_number(record.first_contact_time),
          optional_number(record.min_clearance),
          std::to_string(record.ticks),
          optional_number(record.peak_rss_mib),
          optional_count(record.cells_walked),
          optional_count(record.static_rectangles_tested),
          optional_count(record.moving_rectangles_tested),
          optional_count(record.points_visited)};
}

}  // namespace replan::experiments
