#include "experiments/sim/run_replay.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "experiments/sim/replay_page.h"
#include "experiments/sim/simulation.h"
#include "planners/catalogue/planner_catalogue.h"
#include "support/test_files.h"

using namespace replan::experiments;
using replan::test_support::source;

namespace {

Scenario dynamic_map1() {
  Scenario scenario;
  scenario.name = "office-dynamic";
  scenario.source = source("tests/data/worlds/in-code.toml");
  scenario.map = source("data/maps/office.rmap");
  scenario.environment = Environment::dynamic;
  scenario.moving.count = 30;
  scenario.moving.positions = source("data/maps/office-dynamic.moving.txt");
  scenario.cutoff_seconds = 20;
  return scenario;
}

const replan::planners::PlannerDescription& baseline() { return *replan::planners::find_planner("rrt-connect"); }

// The numbers of the flat array after `"key":[` in the replay's JSON.
std::vector<double> json_numbers(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":[");
  REQUIRE(at != std::string::npos);
  std::istringstream in(json.substr(at + key.size() + 4));
  std::vector<double> numbers;
  double value = 0;
  char separator = ',';
  while (separator == ',' && in >> value) {
    numbers.push_back(value);
    in >> separator;
  }
  return numbers;
}

// The rows of the array of flat arrays after `"key":[`: [[1,2],[],[3]] gives three rows.
std::vector<std::vector<double>> json_rows(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":[");
  REQUIRE(at != std::string::npos);
  std::istringstream in(json.substr(at + key.size() + 4));
  std::vector<std::vector<double>> rows;
  char c = 0;
  while (in >> c && c == '[') {
    std::vector<double> row;
    if (in.peek() == ']') {
      in >> c;
    } else {
      double value = 0;
      while (in >> value >> c) {
        row.push_back(value);
        if (c == ']') break;
      }
    }
    rows.push_back(std::move(row));
    in >> c;  // ',' before the next row, or the closing ']'
    if (c != ',') break;
  }
  return rows;
}

// Column `column` of every data row of a trace, after its comment lines and header.
std::vector<double> trace_column(const std::string& trace, std::size_t column) {
  std::istringstream in(trace);
  std::string line;
  std::vector<double> values;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line.front() == '#') continue;
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    std::istringstream fields(line);
    std::string field;
    for (std::size_t i = 0; i <= column; ++i) std::getline(fields, field, ',');
    values.push_back(std::stod(field));
  }
  return values;
}

struct Recorded {
  RunRecord record;
  std::string trace;
  std::string json;
};

Recorded record_run(const Scenario& scenario, int run) {
  std::ostringstream trace, json;
  RunReplay replay;
  RunOutputs outputs;
  outputs.trace = &trace;
  outputs.replay = &replay;
  Recorded recorded{simulate_run(scenario, baseline(), run, outputs), {}, {}};
  replay.write_json(json);
  recorded.trace = trace.str();
  recorded.json = json.str();
  return recorded;
}

// Every column but planning_cpu_seconds, which is measured (peak_rss_mib is empty outside a child).
std::vector<std::string> deterministic_values(const RunRecord& record) {
  std::vector<std::string> values = replan::experiments::run_record_values(record);
  const auto& columns = replan::experiments::run_record_columns();
  const auto cpu = std::find(columns.begin(), columns.end(), "planning_cpu_seconds") - columns.begin();
  values.erase(values.begin() + cpu);
  return values;
}

}  // namespace

TEST_CASE("recording a replay leaves the run's record as it is", "[replay]") {
  const Scenario scenario = dynamic_map1();
  const RunRecord plain = simulate_run(scenario, baseline(), 2);
  const Recorded recorded = record_run(scenario, 2);
  CHECK(deterministic_values(recorded.record) == deterministic_values(plain));
}

TEST_CASE("a replay holds the trace's robot and obstacles at every tick, to a hundredth", "[replay]") {
  const Recorded recorded = record_run(dynamic_map1(), 2);
  const std::vector<double> robot = json_numbers(recorded.json, "robot");
  const std::vector<double> trace_x = trace_column(recorded.trace, 2), trace_y = trace_column(recorded.trace, 3);
  REQUIRE(trace_x.size() == recorded.record.ticks + 1);
  REQUIRE(robot.size() == 2 * trace_x.size());
  for (std::size_t tick = 0; tick < trace_x.size(); ++tick) {
    INFO("tick " << tick);
    CHECK(std::abs(robot[2 * tick] - trace_x[tick]) <= 0.0051);
    CHECK(std::abs(robot[2 * tick + 1] - trace_y[tick]) <= 0.0051);
  }
  // Every moving obstacle at the last tick: the trace's last row from column 5 on.
  const std::vector<std::vector<double>> moving = json_rows(recorded.json, "moving");
  REQUIRE(moving.size() == trace_x.size());
  REQUIRE(moving.back().size() == 2 * 30);
  for (std::size_t i = 0; i < moving.back().size(); ++i) {
    INFO("coordinate " << i);
    CHECK(std::abs(moving.back()[i] - trace_column(recorded.trace, 5 + i).back()) <= 0.0051);
  }
}

TEST_CASE("a replay marks each contact at the tick during which it began", "[replay]") {
  const Recorded recorded = record_run(dynamic_map1(), 2);
  REQUIRE(recorded.record.contacts > 0);
  REQUIRE(recorded.record.first_contact_time);
  const std::vector<std::vector<double>> contacts = json_rows(recorded.json, "contacts");
  REQUIRE(contacts.size() == recorded.record.contacts);
  // Each is [tick, time, x, y, obstacle]; the tick k covers [(k - 1) dt, k dt].
  const double tick = contacts.front()[0], time = contacts.front()[1], dt = 0.05;
  CHECK(time == *recorded.record.first_contact_time);
  CHECK((tick - 1) * dt <= time);
  CHECK(time <= tick * dt);
}

TEST_CASE("a replay page carries its JSON inside the template, a title unable to end the script", "[replay]") {
  Scenario scenario = dynamic_map1();
  scenario.name = "a</script><b>";
  scenario.cutoff_seconds = 1;
  RunReplay replay;
  RunOutputs outputs;
  outputs.replay = &replay;
  simulate_run(scenario, baseline(), 0, outputs);
  std::ostringstream json, page;
  replay.write_json(json);
  replan::experiments::write_replay_page(replay, page);
  const std::string text = page.str();
  CHECK(text.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(text.find(json.str()) != std::string::npos);
  CHECK(text.find("{{replay}}") == std::string::npos);
  CHECK(json.str().find("a\\u003c/script>\\u003cb>") != std::string::npos);
  // The template's own two scripts end; the title ends none.
  std::size_t ends = 0;
  for (std::size_t at = text.find("</script>"); at != std::string::npos; at = text.find("</script>", at + 1)) ++ends;
  CHECK(ends == 2);
}
