#include "experiments/cli/verify_command.h"

#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "experiments/scenario/scenario_error.h"
#include "experiments/scenario/scenario_reader.h"
#include "experiments/sim/execution_check.h"
#include "geometry/base/number_text.h"
#include "geometry/base/parse_decimal.h"
#include "geometry/collision/penetration.h"
#include "geometry/exact/contact.h"
#include "geometry/maps/map_reader.h"

namespace replan::experiments {

std::vector<geometry::Point> read_path_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::vector<geometry::Point> waypoints;
  std::string line;
  for (std::size_t line_number = 1; std::getline(in, line); ++line_number) {
    const std::string where = file.string() + ":" + std::to_string(line_number);
    std::istringstream fields(line.substr(0, line.find('#')));
    std::vector<double> numbers;
    for (std::string field; fields >> field;) {
      const ParsedDecimal parsed = parse_finite_decimal(field);
      if (!parsed.value) throw std::runtime_error(where + ": " + parsed.problem);
      numbers.push_back(*parsed.value);
    }
    if (numbers.empty()) continue;
    if (numbers.size() != 2) {
      throw std::runtime_error(where + ": expected a waypoint 'x y', got " + std::to_string(numbers.size()) +
                               " numbers");
    }
    waypoints.push_back({numbers[0], numbers[1]});
  }
  // getline stops both at the end and on a read error (a directory, an I/O error).
  if (in.bad() || !in.eof()) throw std::runtime_error(file.string() + ": cannot be read");
  if (waypoints.size() < 2) {
    throw std::runtime_error(file.string() + ": a path needs at least two waypoints, this one has " +
                             std::to_string(waypoints.size()));
  }
  return waypoints;
}

std::size_t run_verify(const VerifyOptions& options, std::ostream& out) {
  const geometry::Map map = geometry::read_map(options.map, {options.robot_half_size, options.pbm_scale});
  const std::vector<geometry::Point> waypoints = read_path_file(options.path);
  const geometry::PenetrationChecker checker(map);
  std::size_t colliding = 0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const geometry::Segment segment{waypoints[i - 1], waypoints[i]};
    const auto met = checker.penetrations(segment);
    if (!met.empty()) ++colliding;
    for (const geometry::Penetration& penetration : met) {
      out << "segment " << i << " (" << number_text(segment.source.x) << ' ' << number_text(segment.source.y) << " -> "
          << number_text(segment.target.x) << ' ' << number_text(segment.target.y) << "): "
          << (penetration.obstacle == geometry::map_boundary_id ? std::string("boundary")
                                                                : "obstacle " + std::to_string(penetration.obstacle))
          << ", penetration " << number_text(penetration.depth) << '\n';
    }
  }
  const std::size_t segments = waypoints.size() - 1;
  if (colliding == 0) {
    out << "free: all " << segments << " segments\n";
  } else {
    out << "in collision: " << colliding << " of " << segments << " segments\n";
  }
  return colliding;
}

std::size_t run_verify_execution(const VerifyExecutionOptions& options, std::ostream& out) {
  const std::vector<Scenario> scenarios = read_scenarios(options.scenario);
  if (scenarios.size() != 1) {
    throw ScenarioError(options.scenario.string(), 0,
                        "holds " + std::to_string(scenarios.size()) + " scenarios; verify takes a file of one");
  }
  const Scenario& scenario = scenarios.front();
  if (options.run < 0 || options.run >= scenario.runs) {
    throw std::runtime_error("run " + std::to_string(options.run) + " is outside the scenario's runs 0.." +
                             std::to_string(scenario.runs - 1));
  }
  const std::vector<TracedTick> trace = read_trace(options.trace);
  std::vector<ExecutionContact> contacts;
  try {
    contacts = check_execution(scenario, options.run, trace);
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(options.trace.string() + ": " + error.what());
  }
  for (const ExecutionContact& contact : contacts) {
    out << "contact at " << number_text(contact.time) << " s: ";
    if (contact.obstacle == geometry::map_boundary_id) {
      out << "boundary";
    } else {
      out << "obstacle " << contact.obstacle << (contact.moving ? " (moving)" : " (static)");
    }
    if (contact.depth) out << ", penetration " << number_text(*contact.depth);
    out << '\n';
  }
  const std::size_t ticks = trace.size() - 1;
  if (contacts.empty()) {
    out << "free: no contact in " << ticks << " ticks\n";
  } else {
    out << "in contact: " << contacts.size() << " contacts in " << ticks << " ticks, the first at "
        << number_text(contacts.front().time) << " s\n";
  }
  return contacts.size();
}

}  // namespace replan::experiments
