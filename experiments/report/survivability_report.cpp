#include "experiments/report/survivability_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "experiments/report/external_program.h"
#include "experiments/report/gnuplot_runner.h"
#include "experiments/scenario/scenario_reader.h"
#include "geometry/base/csv.h"
#include "geometry/base/number_text.h"

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

std::vector<double> touch_times(const ScenarioSurvival& survival) {
  std::vector<double> times;
  for (const Survival& place : survival.places) {
    if (place.touched_seconds) times.push_back(*place.touched_seconds);
  }
  std::ranges::sort(times);
  return times;
}

void write_rows(const std::vector<ScenarioSurvival>& survivals, const fs::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << csv_line({"scenario", "run", "place_x", "place_y", "touched_seconds"});
  for (const ScenarioSurvival& survival : survivals) {
    for (const Survival& place : survival.places) {
      out << csv_line({survival.scenario, std::to_string(place.run), number_text(place.place.x),
                       number_text(place.place.y), place.touched_seconds ? number_text(*place.touched_seconds) : ""});
    }
  }
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

// One block per scenario: the share of places still untouched after each touch.
void write_curves(const std::vector<ScenarioSurvival>& survivals, double horizon, const fs::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  for (const ScenarioSurvival& survival : survivals) {
    out << "\"" << survival.scenario << "\"\n0 1\n";
    const std::vector<double> times = touch_times(survival);
    const auto count = static_cast<double>(survival.places.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
      out << number_text(times[k]) << ' ' << number_text(1 - static_cast<double>(k + 1) / count) << '\n';
    }
    out << number_text(horizon) << ' ' << number_text(1 - static_cast<double>(times.size()) / count) << "\n\n\n";
  }
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace

double ScenarioSurvival::touched_share() const {
  if (places.empty()) return 0;
  return static_cast<double>(touch_times(*this).size()) / static_cast<double>(places.size());
}

std::optional<double> ScenarioSurvival::median_seconds() const {
  const std::vector<double> times = touch_times(*this);
  // The median of all places, the untouched ones at +infinity: defined while it is a touch.
  if (2 * times.size() <= places.size()) return std::nullopt;
  const std::size_t n = places.size();
  return n % 2 == 1 ? times[n / 2] : (times[n / 2 - 1] + times[n / 2]) / 2;
}

std::vector<ScenarioSurvival> write_survivability(const SurvivabilityOptions& options, std::ostream& summary) {
  require_program("gnuplot", "gnuplot-nox");
  std::vector<ScenarioSurvival> survivals;
  for (const fs::path& file : options.scenario_files) {
    for (const Scenario& scenario : read_scenarios(file)) {
      if (scenario.moving.count == 0) continue;
      survivals.push_back({scenario.name, survival_of(scenario, options.survival)});
    }
  }
  const fs::path figures = options.out / "figures";
  fs::create_directories(figures / "data");
  write_rows(survivals, options.out / "survivability.csv");
  write_curves(survivals, options.survival.horizon_seconds, figures / "data" / "survivability.dat");
  std::string styles;
  for (std::size_t i = 0; i < survivals.size(); ++i) styles += (i == 0 ? "" : " ") + std::to_string(i + 1);
  GnuplotRunner gnuplot(options.plots, figures);
  gnuplot.draw("survivability.gp", {{"data", "data/survivability.dat"},
                                    {"output", "survivability"},
                                    {"horizon", number_text(options.survival.horizon_seconds)},
                                    {"styles", styles}});
  gnuplot.write_log();

  std::ofstream table(options.out / "survivability.md", std::ios::binary | std::ios::trunc);
  const auto write_table = [&](std::ostream& out) {
    out << "| scenario | places | touched within " << number_text(options.survival.horizon_seconds)
        << " s | median survival [s] |\n| --- | ---: | ---: | ---: |\n";
    for (const ScenarioSurvival& survival : survivals) {
      const auto median = survival.median_seconds();
      out << "| " << survival.scenario << " | " << survival.places.size() << " | "
          << number_text(std::round(1000 * survival.touched_share()) / 10) << " % | "
          << (median ? number_text(std::round(100 * *median) / 100) : "> horizon/2 untouched") << " |\n";
    }
  };
  write_table(table);
  if (!table.flush()) throw std::runtime_error((options.out / "survivability.md").string() + ": cannot be written");
  write_table(summary);
  return survivals;
}

}  // namespace replan::experiments
