#include "experiments/cli/run_command.h"

#include <fstream>
#include <stdexcept>

#include "experiments/scenario/planner_parameters.h"
#include "experiments/scenario/scenario_error.h"
#include "experiments/scenario/scenario_reader.h"
#include "experiments/sim/replay_page.h"
#include "experiments/sim/run_record_json.h"
#include "experiments/sim/simulation.h"
#include "experiments/sim/svg_writer.h"

namespace replan::experiments {
namespace {

Scenario choose_scenario(const RunCommandOptions& options) {
  std::vector<Scenario> scenarios = read_scenarios(options.scenario);
  if (options.variant) {
    for (Scenario& scenario : scenarios) {
      if (scenario.name == *options.variant) return std::move(scenario);
    }
  } else if (scenarios.size() == 1) {
    return std::move(scenarios.front());
  }
  std::string names;
  for (const Scenario& scenario : scenarios) names += " " + scenario.name;
  throw ScenarioError(options.scenario.string(), 0,
                      (options.variant ? "has no scenario named '" + *options.variant + "'"
                                       : std::string("holds several scenarios; choose one with --variant")) +
                          "; it holds:" + names);
}

std::ofstream open_output(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot be written");
  return out;
}

// Closing flushes what is buffered, so a full disk shows only then.
void close_output(std::ofstream& out, const std::filesystem::path& path) {
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot be written (disk full or an I/O error)");
}

}  // namespace

void run_run(const RunCommandOptions& options, std::ostream& out) {
  const Scenario scenario = choose_scenario(options);
  check_planner_names(scenario);
  const planners::PlannerDescription* planner = planners::find_planner(options.planner);
  if (!planner) {
    throw std::runtime_error("no planner named '" + options.planner + "' (replan list-planners lists them)");
  }
  if (options.run < 0 || options.run >= scenario.runs) {
    throw std::runtime_error("run " + std::to_string(options.run) + " is outside the scenario's runs 0.." +
                             std::to_string(scenario.runs - 1));
  }
  std::optional<std::ofstream> trace;
  if (options.trace) trace = open_output(*options.trace);
  RunPicture picture;
  geometry::Map map;
  RunOutputs outputs;
  if (trace) outputs.trace = &*trace;
  if (options.svg) {
    outputs.picture = &picture;
    outputs.map = &map;
  }
  RunReplay replay;
  if (options.html) outputs.replay = &replay;
  const RunRecord record = simulate_run(scenario, *planner, options.run, outputs);
  if (trace) close_output(*trace, *options.trace);
  if (options.svg) {
    std::ofstream svg = open_output(*options.svg);
    write_svg(picture, svg);
    close_output(svg, *options.svg);
  }
  if (options.html) {
    std::ofstream html = open_output(*options.html);
    write_replay_page(replay, html);
  }
  write_json(record, out);
}

}  // namespace replan::experiments
