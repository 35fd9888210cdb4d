#include "experiments/report/report_standings.h"

#include <catch2/catch.hpp>

#include <sstream>

using namespace replan::experiments;

namespace {

PlannerSummary planner(const std::string& scenario, const std::string& name, std::size_t successes,
                       std::size_t without_contact, std::optional<double> time) {
  PlannerSummary summary;
  summary.scenario = scenario;
  summary.planner = name;
  summary.runs = 10;
  summary.successes = successes;
  summary.successes_without_contact = without_contact;
  summary.time_mean = time;
  return summary;
}

// Worked by hand: in A, p2 leads without contact (90 % against 80 %), p1 and p2 tie by
// S.R. (both rank 1, p3 third) and p3 has no time; in B, p1 leads everywhere.
Summary two_scenarios() {
  Summary summary;
  summary.planners = {planner("A", "p1", 10, 8, 5), planner("A", "p2", 10, 9, 4), planner("A", "p3", 0, 0, {}),
                      planner("B", "p1", 10, 10, 3), planner("B", "p2", 5, 5, 6)};
  return summary;
}

std::vector<std::pair<std::string, std::size_t>> ranks(const std::vector<RankedValue>& values) {
  std::vector<std::pair<std::string, std::size_t>> result;
  for (const RankedValue& value : values) result.emplace_back(value.planner, value.rank);
  return result;
}

using Ranks = std::vector<std::pair<std::string, std::size_t>>;

}  // namespace

TEST_CASE("standings rank every planner three ways per scenario, ties sharing a rank", "[standings]") {
  const std::vector<ScenarioStandings> result = standings(two_scenarios());
  REQUIRE(result.size() == 2);
  const ScenarioStandings& a = result[0];
  CHECK(a.scenario == "A");
  CHECK(ranks(a.by_success_without_contact) == Ranks{{"p2", 1}, {"p1", 2}, {"p3", 3}});
  CHECK(ranks(a.by_success) == Ranks{{"p1", 1}, {"p2", 1}, {"p3", 3}});
  CHECK(ranks(a.by_time) == Ranks{{"p2", 1}, {"p1", 2}});
  CHECK(ranks(result[1].by_time) == Ranks{{"p1", 1}, {"p2", 2}});
}

TEST_CASE("overall standings: mean ranks over the scenarios a planner ran in", "[standings]") {
  const std::vector<OverallStanding> overall = overall_standings(standings(two_scenarios()));
  REQUIRE(overall.size() == 3);
  // p1 and p2 tie at 1.5 without contact; p1's S.R. ranks (1, 1) beat p2's (1, 2).
  CHECK(overall[0].planner == "p1");
  CHECK(overall[0].success_without_contact_rank == 1.5);
  CHECK(overall[0].success_rank == 1);
  CHECK(overall[0].time_rank == 1.5);
  CHECK(overall[1].planner == "p2");
  CHECK(overall[1].success_rank == 1.5);
  CHECK(overall[2].planner == "p3");
  CHECK(overall[2].scenarios == 1);
  CHECK(overall[2].success_without_contact_rank == 3);
  CHECK_FALSE(overall[2].time_rank);

  std::ostringstream markdown;
  write_standings_markdown(standings(two_scenarios()), markdown);
  CHECK_THAT(markdown.str(), Catch::Contains("| p3 | 0 % (3) | 0 % (3) | -- |"));
  CHECK_THAT(markdown.str(), Catch::Contains("| p2 | 90 % (1) | 100 % (1) | 4.00 s (1) |"));
}
