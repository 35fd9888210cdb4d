#include "experiments/cli/describe_command.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "geometry/base/number_text.h"
#include "planners/catalogue/planner_catalogue.h"
#include "planners/catalogue/plugin_loader.h"

namespace replan::experiments {
namespace {

std::string range_text(const planners::ParameterDeclaration& parameter) {
  if (!parameter.choices.empty()) {
    std::string choices;
    for (const std::string& choice : parameter.choices) choices += (choices.empty() ? "" : ", ") + choice;
    return "one of " + choices;
  }
  return std::string(parameter.integer ? "integer " : "") + "in [" + number_text(parameter.min) + ", " +
         number_text(parameter.max) + "]";
}

std::string default_text(const planners::ParameterDeclaration& parameter) {
  const auto index = static_cast<std::size_t>(parameter.default_value);
  if (!parameter.choices.empty() && index < parameter.choices.size()) return parameter.choices[index];
  return number_text(parameter.default_value);
}

}  // namespace

void run_describe(const std::string& name, std::ostream& out) {
  const auto suggestion = [&name] {
    const auto closest = closest_name(name, planners::planner_names());
    return closest ? "; did you mean '" + *closest + "'?" : std::string();
  };
  const planners::PlannerDescription* planner = nullptr;
  try {
    planner = planners::find_planner(name);
  } catch (const std::invalid_argument& unavailable) {  // an ompl: name OMPL does not offer here
    throw std::invalid_argument(unavailable.what() + suggestion());
  }
  if (!planner) {
    throw std::invalid_argument("no planner named '" + name + "'" + suggestion() +
                                " (replan list-planners lists them)");
  }
  out << planner->name << ": " << planner->summary << '\n';
  if (!planner->citation.empty()) out << "citation: " << planner->citation << '\n';
  if (const planners::LoadedPlugin* plugin = planners::plugin_of(planner->name)) {
    out << "plugin: " << plugin->file.string() << " (" << plugin->content_hash << ")\n";
  }
  if (planner->parameters.empty()) {
    out << "no parameters\n";
    return;
  }
  out << "parameters (set them in a scenario's [planners." << planner->name << "] table):\n";
  for (const planners::ParameterDeclaration& parameter : planner->parameters) {
    out << "  " << parameter.name << " = " << default_text(parameter) << ", " << range_text(parameter) << "\n    "
        << parameter.meaning << '\n';
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // One row of the dynamic programme at a time: row[j] is the distance between the
  // first i characters of a and the first j of b.
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  std::optional<std::string> closest;
  std::size_t best = 0;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = edit_distance(name, candidate);
    if (3 * distance > std::max(name.size(), candidate.size())) continue;
    if (!closest || distance < best) {
      closest = candidate;
      best = distance;
    }
  }
  return closest;
}

}  // namespace replan::experiments
