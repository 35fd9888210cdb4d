#include "experiments/runner/conformance.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <functional>
#include <random>
#include <set>

#include "experiments/scenario/scenario_reader.h"
#include "experiments/sim/simulation.h"
#include "geometry/maps/map_reader.h"
#include "planners/catalogue/planner_catalogue.h"
#include "support/exact_oracle.h"
#include "support/test_files.h"

using namespace replan::experiments;
using namespace replan::planners;
using replan::test_support::source;

namespace {

const std::filesystem::path& scenarios() {
  static const std::filesystem::path folder = source("data/scenarios");
  return folder;
}

// OMPL planners left out, and why (measured with `replan conform NAME`, Debian's OMPL
// 1.5.2); every other planner, replan's own and OMPL's, must pass every check.
const std::set<std::string>& left_out() {
  static const std::set<std::string> names{
      // A tick over its budget by 64 % and 107 %: more work between two polls of the
      // termination condition than the quarter a last step may take.
      "ompl:RRTXstatic",
      "ompl:RRTsharp",
      // A path on half of the static seeds only.
      "ompl:RLRT",
      // Not deterministic (PRM grows its roadmap on a thread of its own while it looks for a
      // solution), and PRM's max_nearest_neighbors default reads 0, outside OMPL's 8 to 1000.
      "ompl:PRM",
      "ompl:PRMstar",
      "ompl:LazyPRM",  // max_nearest_neighbors, as PRM
      // Do not finish in 90 s: LazyRRT's one solve() removes invalid motions from its GNAT
      // one by one, each a rebuild, between two polls; AITstar (not looked into).
      "ompl:LazyRRT",
      "ompl:AITstar",
      // Conform, but take 12 to 40 s each: too slow for a unit test.
      "ompl:LazyPRMstar",
      "ompl:PDST",
      "ompl:STRIDE",
  };
  return names;
}

// Independent of the suite's own check: the GMP oracle on the true map, hidden obstacles
// included, re-read from the scenario file.
bool oracle_certifies(const OfferedPath& offered) {
  const auto read = replan::experiments::read_scenarios(offered.scenario_file);
  REQUIRE(read.size() == 1);
  replan::geometry::MapReadOptions options;
  options.robot_half_size = read.front().robot_half_size;
  const replan::geometry::Map map = replan::geometry::read_map(read.front().map, options);
  const replan::testing::ExactWorld oracle(map, true);
  const auto& waypoints = offered.waypoints;
  if (waypoints.size() < 2 || waypoints.front() != *map.start || waypoints.back() != *map.goal) return false;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if (!oracle.is_free({waypoints[i - 1], waypoints[i]})) return false;
  }
  return true;
}

// The names of the checks a result fails.
std::vector<std::string> failed(const ConformanceResult& result) {
  std::vector<std::string> names;
  for (const auto& check : result.checks) {
    if (!check.passed) names.push_back(check.name);
  }
  return names;
}

const PlannerDescription& rrt_connect() { return *replan::planners::find_planner("rrt-connect"); }

// rrt-connect with one more parameter, whose default lies outside its own range.
PlannerDescription with_default_out_of_range() {
  PlannerDescription planner = rrt_connect();
  planner.name = "default-out-of-range";
  planner.parameters.push_back({"reach", 2, 0, 1, false, "a default the range excludes"});
  return planner;
}

// rrt-connect seeded from the machine's entropy instead of the run's stream.
PlannerDescription unseeded() {
  PlannerDescription planner = rrt_connect();
  planner.name = "unseeded";
  planner.make = [](PlannerSetup setup) {
    setup.random = replan::Random(std::random_device{}());
    return rrt_connect().make(std::move(setup));
  };
  return planner;
}

// rrt-connect holding the robot still (the path it offers is rrt-connect's, which the
// robot would leave behind), and doing something more after each plan().
class HeldRrtConnect final : public Planner {
 public:
  using After = std::function<void(const PlanningContext&, const Budget&)>;
  HeldRrtConnect(PlannerSetup setup, After after)
      : planner_(rrt_connect().make(std::move(setup))), after_(std::move(after)) {}
  void plan(const PlanningContext& context, const Budget& budget) override {
    planner_->plan(context, budget);
    path_ = planner_->path();
    after_(context, budget);
  }
  bool may_advance() const override { return false; }
  void append_tree_edges(std::vector<replan::geometry::Segment>&) const override {}

 private:
  std::unique_ptr<Planner> planner_;
  After after_;
};

PlannerDescription held_rrt_connect(const std::string& name, const HeldRrtConnect::After& after) {
  return {name, "rrt-connect, the robot held", {}, [after](PlannerSetup setup) {
            return std::make_unique<HeldRrtConnect>(std::move(setup), after);
          }};
}

// Offers the straight line to the goal, through whatever lies between.
class ThroughWalls final : public Planner {
 public:
  void plan(const PlanningContext& context, const Budget&) override { path_ = Path({context.robot, context.goal}); }
  bool may_advance() const override { return true; }
  void append_tree_edges(std::vector<replan::geometry::Segment>&) const override {}
};

}  // namespace

TEST_CASE("every planner of the catalogue passes every conformance check", "[conformance]") {
  for (const std::string& name : replan::planners::planner_names()) {
    if (left_out().contains(name)) continue;
#ifdef REPLAN_SANITIZED_TESTS
    // Ten to fifty times slower, OMPL's would take minutes; their own tests run there.
    if (name.starts_with("ompl:")) continue;
#endif
    DYNAMIC_SECTION(name) {
      const ConformanceResult result = check_conformance(*replan::planners::find_planner(name), scenarios());
      REQUIRE(result.checks.size() == 5);
      for (const auto& check : result.checks) {
        INFO(check.name << ": " << check.detail);
        CHECK(check.passed);
      }
      // At least a majority of the six seeds offers a path; the GMP oracle agrees with each.
      CHECK(result.offered_paths.size() >= 4);
      for (const OfferedPath& offered : result.offered_paths) {
        INFO(offered.scenario_file.filename().string() << " seed " << offered.seed);
        CHECK(oracle_certifies(offered));
      }
    }
  }
}

TEST_CASE("a planner that breaks one rule fails that check alone", "[conformance]") {
  SECTION("a default outside its range") {
    CHECK(failed(check_conformance(with_default_out_of_range(), scenarios())) == std::vector<std::string>{"defaults"});
  }
  SECTION("a path through walls") {
    const PlannerDescription planner{
        "through-walls", "offers the straight line", {}, [](PlannerSetup) { return std::make_unique<ThroughWalls>(); }};
    const ConformanceResult result = check_conformance(planner, scenarios());
    CHECK(failed(result) == std::vector<std::string>{"static-paths"});
    REQUIRE_FALSE(result.offered_paths.empty());
    CHECK_FALSE(oracle_certifies(result.offered_paths.front()));
  }
  SECTION("work beyond the budget") {
    // Once its budget is spent, as much work again.
    const auto planner = held_rrt_connect("budget-ignoring", [](const PlanningContext& context, const Budget& budget) {
      const double given = budget.spent();
      while (budget.spent() < 2 * given) static_cast<void>(context.known.is_free(context.goal));
    });
    CHECK(failed(check_conformance(planner, scenarios())) == std::vector<std::string>{"work-per-tick"});
  }
  SECTION("a crash in a closed-loop run") {
    // The process ends a second into a run, as a sanitizer's report ends it (the static
    // check's clock stands at 0).
    const auto planner = held_rrt_connect("crashing", [](const PlanningContext& context, const Budget&) {
      if (context.now > 1) std::_Exit(3);
    });
    const ConformanceResult result = check_conformance(planner, scenarios());
    CHECK(failed(result) == std::vector<std::string>{"closed-loop"});
    CHECK(result.checks.back().detail == "dynamic-map1 crashed: exited with status 3");
  }
  SECTION("a random source outside the run's seed") {
    CHECK(failed(check_conformance(unseeded(), scenarios())) == std::vector<std::string>{"deterministic"});
  }
}

TEST_CASE("the per-tick work the budget check reads adds up to the run's C.C. and N.N. and changes nothing",
          "[conformance]") {
  auto scenario = replan::experiments::read_scenarios(scenarios() / "dynamic-map1.toml").front();
  scenario.cutoff_seconds = 3;
  const PlannerDescription& planner = *replan::planners::find_planner("multistage");
  std::vector<double> tick_work;
  replan::experiments::RunOutputs outputs;
  outputs.tick_work = &tick_work;
  auto observed = replan::experiments::simulate_run(scenario, planner, 2, outputs);
  auto plain = replan::experiments::simulate_run(scenario, planner, 2);
  // In work mode the robot plans every tick, and only the planner queries what it knows.
  CHECK(tick_work.size() == observed.ticks);
  double total = 0;
  for (const double work : tick_work) total += work;
  CHECK(total == static_cast<double>(observed.collision_checks + observed.lookups));
  observed.planning_cpu_seconds = plain.planning_cpu_seconds = 0;
  CHECK(replan::experiments::run_record_values(observed) == replan::experiments::run_record_values(plain));
}
