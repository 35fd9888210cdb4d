#include "experiments/scenario/toml_value.h"

namespace replan::experiments {

std::optional<ScenarioValue> single_value(const toml::node& node) {
  if (const auto* boolean = node.as_boolean()) return ScenarioValue(boolean->get());
  if (const auto* integer = node.as_integer()) return ScenarioValue(integer->get());
  if (const auto* real = node.as_floating_point()) return ScenarioValue(real->get());
  if (const auto* text = node.as_string()) return ScenarioValue(text->get());
  return std::nullopt;
}

}  // namespace replan::experiments
