#include "planners/core/parameter_table.h"

#include <catch2/catch.hpp>
#include <stdexcept>

#include "planners/catalogue/make_planner.h"
#include "planners/core/parameter_check.h"

using namespace replan::planners;

namespace {

enum class Shape { round, square, oblong };

// A hand-made settings struct: its defaults are these initialisers, and nowhere else.
struct Probe {
  double reach = 2.5;
  int tries = 7;
  bool careful = true;
  Shape shape = Shape::square;
};

const ParameterTable<Probe>& probe_table() {
  using Table = ParameterTable<Probe>;
  static const Table table({
      Table::number(
          "reach", 0.5, 10, [](auto& s) -> auto& { return s.reach; }, "how far"),
      Table::integer(
          "tries", 1, 100, [](auto& s) -> auto& { return s.tries; }, "how often"),
      Table::flag(
          "careful", [](auto& s) -> auto& { return s.careful; }, "whether to look"),
      Table::choice(
          "shape", {"round", "square", "oblong"}, [](auto& s) -> auto& { return s.shape; }, "what form"),
  });
  return table;
}

PlannerDescription probe_description() { return {"probe", "", probe_table().declarations(), nullptr}; }

}  // namespace

TEST_CASE("a table declares each field with the struct's default", "[parameters]") {
  const std::vector<ParameterDeclaration> declarations = probe_table().declarations();
  REQUIRE(declarations.size() == 4);
  CHECK(declarations[0].name == "reach");
  CHECK(declarations[0].default_value == 2.5);
  CHECK(declarations[0].min == 0.5);
  CHECK(declarations[0].max == 10);
  CHECK_FALSE(declarations[0].integer);
  CHECK(declarations[0].meaning == "how far");
  CHECK(declarations[1].default_value == 7);
  CHECK(declarations[1].integer);
  // A flag is the integer 0 or 1; a choice is the index of its name.
  CHECK(declarations[2].default_value == 1);
  CHECK(declarations[2].integer);
  CHECK(declarations[2].max == 1);
  CHECK(declarations[3].default_value == 1);
  CHECK(declarations[3].max == 2);
  CHECK(declarations[3].choices == std::vector<std::string>{"round", "square", "oblong"});
}

TEST_CASE("a table binds each value into its own field", "[parameters]") {
  const Probe untouched = probe_table().bind({});
  CHECK(untouched.reach == 2.5);
  CHECK(untouched.tries == 7);
  CHECK(untouched.careful);
  CHECK(untouched.shape == Shape::square);

  const Probe bound = probe_table().bind({{"reach", 4}, {"tries", 12}, {"careful", 0}, {"shape", 2}});
  CHECK(bound.reach == 4);
  CHECK(bound.tries == 12);
  CHECK_FALSE(bound.careful);
  CHECK(bound.shape == Shape::oblong);
  // One value leaves the other fields at their defaults.
  const Probe one = probe_table().bind({{"tries", 3}});
  CHECK(one.tries == 3);
  CHECK(one.reach == 2.5);
  CHECK(one.shape == Shape::square);
}

TEST_CASE("checked values: defaults filled, bad names and values refused with the reason", "[parameters]") {
  const PlannerDescription probe = probe_description();
  const auto defaults = checked_parameters(probe, {});
  CHECK(defaults.size() == 4);
  CHECK(defaults.at("reach") == 2.5);
  CHECK(checked_parameters(probe, {{"reach", 10}}).at("reach") == 10);  // the range is closed
  CHECK_THROWS_WITH(checked_parameters(probe, {{"raech", 3}}),
                    "planner 'probe' has no parameter 'raech'; did you mean 'reach'?");
  CHECK_THROWS_WITH(checked_parameters(probe, {{"speed", 3}}), "planner 'probe' has no parameter 'speed'");
  CHECK_THROWS_WITH(checked_parameters(probe, {{"reach", 10.5}}),
                    "planner 'probe': parameter 'reach' must lie in [0.5, 10]");
  CHECK_THROWS_WITH(checked_parameters(probe, {{"tries", 2.5}}),
                    "planner 'probe': parameter 'tries' must be an integer");
  CHECK_THROWS_WITH(checked_parameters(probe, {{"careful", 2}}),
                    "planner 'probe': parameter 'careful' must lie in [0, 1]");
  CHECK_THROWS_WITH(checked_parameters(probe, {{"shape", 3}}),
                    "planner 'probe': parameter 'shape' must be one of \"round\", \"square\", \"oblong\"");
}

TEST_CASE("make_planner suggests the planner or parameter a typo meant", "[parameters]") {
  replan::geometry::LookupCounter lookups;
  CHECK_THROWS_WITH(replan::planners::make_planner("rrt-conect", replan::Random(1), lookups),
                    "no planner 'rrt-conect'; did you mean 'rrt-connect'?");
  CHECK_THROWS_AS(replan::planners::make_planner("no-such-planner", replan::Random(1), lookups), std::invalid_argument);
  CHECK_THROWS_WITH(replan::planners::make_planner("rrt", replan::Random(1), lookups, {{"stpe", 20}}),
                    "planner 'rrt' has no parameter 'stpe'; did you mean 'step'?");
  CHECK(replan::planners::make_planner("rrt", replan::Random(1), lookups, {{"step", 20}}) != nullptr);
}
