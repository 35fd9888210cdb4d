#include "experiments/sim/run_record_json.h"

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

namespace replan::experiments {
namespace {

using Json = nlohmann::ordered_json;  // keys in the order of the record's columns

std::string non_finite_name(double value) {
  if (std::isnan(value)) return "nan";
  return value > 0 ? "inf" : "-inf";
}

class RecordObject {
 public:
  template <typename Value>
  void add(const char* key, const Value& value) {
    object_[key] = value;
  }

  void add_number(const char* key, double value) {
    if (std::isfinite(value)) {
      object_[key] = value;
    } else {
      object_[key] = nullptr;
      non_finite_[key] = non_finite_name(value);
    }
  }

  void add_number(const char* key, const std::optional<double>& value) {
    if (value) {
      add_number(key, *value);
    } else {
      object_[key] = nullptr;
    }
  }

  void add_count(const char* key, const std::optional<std::uint64_t>& value) {
    if (value) {
      object_[key] = *value;
    } else {
      object_[key] = nullptr;
    }
  }

  Json finish() && {
    if (!non_finite_.empty()) object_["non_finite"] = std::move(non_finite_);
    return std::move(object_);
  }

 private:
  Json object_ = Json::object();
  Json non_finite_ = Json::object();
};

}  // namespace

void write_json(const RunRecord& record, std::ostream& out) {
  RecordObject object;
  object.add("scenario", record.scenario);
  object.add("planner", record.planner);
  object.add("run", record.run);
  object.add("seed", record.seed);
  object.add("success", record.success);
  object.add("success_without_contact", record.success_without_contact);
  object.add_number("time_to_goal", record.time_to_goal);
  object.add("collision_checks", record.collision_checks);
  object.add("lookups", record.lookups);
  object.add_number("path_length", record.path_length);
  object.add_number("planning_cpu_seconds", record.planning_cpu_seconds);
  object.add_number("stalled_seconds", record.stalled_seconds);
  object.add("restarts", record.restarts);
  object.add("contacts", record.contacts);
  object.add_number("first_contact_time", record.first_contact_time);
  object.add_number("min_clearance", record.min_clearance);
  object.add("ticks", record.ticks);
  object.add_number("peak_rss_mib", record.peak_rss_mib);
  object.add_count("cells_walked", record.cells_walked);
  object.add_count("static_rectangles_tested", record.static_rectangles_tested);
  object.add_count("moving_rectangles_tested", record.moving_rectangles_tested);
  object.add_count("points_visited", record.points_visited);
  // Invalid UTF-8 in a name is replaced rather than refused: the record is still worth having.
  out << std::move(object).finish().dump(-1, ' ', false, Json::error_handler_t::replace) << '\n';
}

}  // namespace replan::experiments
