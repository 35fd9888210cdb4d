// A planner's parameters as a struct, each field bound to its name, range and reason in
// one table, as the scenario keys are (experiments/scenario/scenario_keys.cpp): an entry
// holds an accessor `[](auto& s) -> auto& { return s.field; }`, so the default is read from
// the struct's default member initialiser and not written again. The table gives the
// declarations the catalogue shows and checks against, and binds checked values into the
// struct.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "planners/core/planner_description.h"

namespace replan::planners {

template <typename Settings>
class ParameterTable {
 public:
  // One parameter: its declaration and how a checked value is stored in its field.
  struct Entry {
    ParameterDeclaration declaration;
    std::function<void(Settings&, double)> store;
  };

  // A real number in the closed range [min, max].
  template <typename Access>
  static Entry number(std::string name, double min, double max, Access access, std::string meaning) {
    Settings defaults{};
    return {{std::move(name), access(defaults), min, max, false, std::move(meaning)},
            [access](Settings& settings, double value) { access(settings) = value; }};
  }

  // A whole number in [min, max], stored in an integral field.
  template <typename Access>
  static Entry integer(std::string name, double min, double max, Access access, std::string meaning) {
    using Field = std::remove_cvref_t<decltype(access(std::declval<Settings&>()))>;
    Settings defaults{};
    return {{std::move(name), static_cast<double>(access(defaults)), min, max, true, std::move(meaning)},
            [access](Settings& settings, double value) { access(settings) = static_cast<Field>(std::llround(value)); }};
  }

  // On or off: declared as the integer 0 or 1, stored in a bool.
  template <typename Access>
  static Entry flag(std::string name, Access access, std::string meaning) {
    Settings defaults{};
    return {{std::move(name), access(defaults) ? 1.0 : 0.0, 0, 1, true, std::move(meaning)},
            [access](Settings& settings, double value) { access(settings) = value != 0; }};
  }

  // An enumeration whose values 0, 1, ... are named `names` in that order; declared by its
  // names and stored as the enumerator.
  template <typename Access>
  static Entry choice(std::string name, std::vector<std::string> names, Access access, std::string meaning) {
    using Field = std::remove_cvref_t<decltype(access(std::declval<Settings&>()))>;
    static_assert(std::is_enum_v<Field>, "a choice is stored in an enumeration");
    const double last = static_cast<double>(names.size()) - 1;
    Settings defaults{};
    const auto default_index = static_cast<std::underlying_type_t<Field>>(access(defaults));
    return {{std::move(name), static_cast<double>(default_index), 0, last, true, std::move(meaning), std::move(names)},
            [access](Settings& settings, double value) { access(settings) = static_cast<Field>(std::llround(value)); }};
  }

  explicit ParameterTable(std::vector<Entry> entries) : entries_(std::move(entries)) {}

  std::vector<ParameterDeclaration> declarations() const {
    std::vector<ParameterDeclaration> declarations;
    for (const Entry& entry : entries_) declarations.push_back(entry.declaration);
    return declarations;
  }

  // Settings{} with each value of `values` that a table entry names stored in its field;
  // the values are checked already (make_planner does).
  Settings bind(const ParameterValues& values) const {
    Settings settings{};
    for (const Entry& entry : entries_) {
      if (const auto value = values.find(entry.declaration.name); value != values.end()) {
        entry.store(settings, value->second);
      }
    }
    return settings;
  }

 private:
  std::vector<Entry> entries_;
};

// A catalogue factory: the setup's values bound by `table` (which must outlive it), then
// PlannerType(setup, parameters, extra...).
template <typename PlannerType, typename Settings, typename... Extra>
std::function<std::unique_ptr<Planner>(PlannerSetup)> planner_factory(const ParameterTable<Settings>& table,
                                                                      Extra... extra) {
  return [&table, extra...](PlannerSetup setup) -> std::unique_ptr<Planner> {
    const Settings parameters = table.bind(setup.parameters);
    return std::make_unique<PlannerType>(std::move(setup), parameters, extra...);
  };
}

}  // namespace replan::planners
