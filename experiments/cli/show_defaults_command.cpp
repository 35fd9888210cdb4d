#include "experiments/cli/show_defaults_command.h"

#include <algorithm>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/scenario/conditions.h"
#include "experiments/scenario/scenario_keys.h"

namespace replan::experiments {
namespace {

std::string_view table_of(std::string_view key_name) {
  const std::size_t dot = key_name.rfind('.');
  return dot == std::string_view::npos ? std::string_view() : key_name.substr(0, dot);
}

// Comment lines of at most 100 columns.
void print_comment(std::ostream& out, std::string_view text) {
  constexpr std::size_t width = 100;
  std::string line = "#";
  while (!text.empty()) {
    const std::size_t end = std::min(text.find(' '), text.size());
    const std::string_view word = text.substr(0, end);
    if (line.size() > 1 && line.size() + 1 + word.size() > width) {
      out << line << '\n';
      line = "#";
    }
    line += ' ';
    line += word;
    text.remove_prefix(std::min(end + 1, text.size()));
  }
  out << line << '\n';
}

}  // namespace

void show_defaults(std::ostream& out) {
  print_comment(out,
                "A replan scenario with every key at its default, as `replan show-defaults` prints it. A key left out "
                "keeps its default; keys shown commented out are unset by default. Files are named relative to this "
                "file.");
  const Scenario defaults;
  // Top-level keys come first: after a [table] header every key belongs to that table.
  std::vector<std::string_view> tables = {std::string_view()};
  for (const ScenarioKey& key : scenario_keys()) {
    if (std::ranges::find(tables, table_of(key.name)) == tables.end()) tables.push_back(table_of(key.name));
  }
  for (const std::string_view table : tables) {
    if (!table.empty()) out << "\n[" << table << "]\n";
    for (const ScenarioKey& key : scenario_keys()) {
      if (table_of(key.name) != table) continue;
      const std::string_view leaf = table.empty() ? key.name : key.name.substr(table.size() + 1);
      out << '\n';
      print_comment(out, key.meaning);
      if (const std::optional<std::string> text = key.value_text(defaults)) {
        out << leaf << " = " << *text << '\n';
      } else {
        out << "# " << leaf << " = " << key.unset_example << '\n';
      }
    }
  }
  out << '\n';
  print_comment(out, "A [" + std::string(planners_table) +
                         ".NAME] table sets parameters of the planner NAME (see its declared parameters), e.g.:");
  out << "# [" << planners_table << ".NAME]\n# parameter = 0.4\n\n";
  print_comment(out, "A [" + std::string(sweep_table) +
                         "] table makes one scenario per value of one key, each named NAME-VALUE; the key is then set "
                         "by the sweep only, e.g.:");
  out << "# [" << sweep_table << "]\n# key = \"moving.count\"\n# values = [10, 20, 30, 40, 50]\n";
  // The other preset: the keys whose values it changes.
  Scenario thesis;
  apply_conditions(thesis, Conditions::thesis);
  out << '\n';
  print_comment(out, "conditions = \"thesis\" sets these keys (a key the file sets keeps the file's value):");
  for (const ScenarioKey& key : scenario_keys()) {
    const std::optional<std::string> today_text = key.value_text(defaults);
    const std::optional<std::string> thesis_text = key.value_text(thesis);
    if (thesis_text && thesis_text != today_text) out << "# " << key.name << " = " << *thesis_text << '\n';
  }
}

}  // namespace replan::experiments
