#include "experiments/sim/run_record_json.h"

#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace {

using replan::experiments::RunRecord;

nlohmann::ordered_json written(const RunRecord& record) {
  std::ostringstream out;
  replan::experiments::write_json(record, out);
  const std::string text = out.str();
  REQUIRE(text.back() == '\n');
  INFO(text);
  return nlohmann::ordered_json::parse(text);  // throws on invalid JSON
}

}  // namespace

TEST_CASE("a run's JSON has the record's columns, in order", "[json]") {
  RunRecord record;
  record.scenario = "s";
  record.planner = "p";
  record.run = 3;
  record.time_to_goal = 7.5;
  record.ticks = 150;
  const auto json = written(record);
  std::vector<std::string> keys;
  for (const auto& item : json.items()) keys.push_back(item.key());
  CHECK(keys == replan::experiments::run_record_columns());
  CHECK(json["run"] == 3);
  CHECK(json["time_to_goal"] == 7.5);
  CHECK(json["first_contact_time"].is_null());
  CHECK(json["ticks"] == 150);
  CHECK_FALSE(json.contains("non_finite"));
}

TEST_CASE("names with tabs, quotes, backslashes and newlines give valid JSON", "[json]") {
  RunRecord record;
  record.scenario = "a\tb\"c\\d\ne\x01";
  record.planner = "rrt\tconnect";
  const auto json = written(record);
  CHECK(json["scenario"] == record.scenario);
  CHECK(json["planner"] == record.planner);
}

TEST_CASE("no inf or nan in JSON: null, and the value named in non_finite", "[json]") {
  RunRecord record;
  record.path_length = std::numeric_limits<double>::infinity();
  record.min_clearance = -std::numeric_limits<double>::infinity();
  record.stalled_seconds = std::numeric_limits<double>::quiet_NaN();
  const auto json = written(record);
  CHECK(json["path_length"].is_null());
  CHECK(json["min_clearance"].is_null());
  CHECK(json["stalled_seconds"].is_null());
  CHECK(json["non_finite"] ==
        nlohmann::ordered_json({{"path_length", "inf"}, {"stalled_seconds", "nan"}, {"min_clearance", "-inf"}}));
}
