#include "experiments/scenario/moving_positions_reader.h"

#include <array>
#include <fstream>
#include <istream>
#include <sstream>
#include <string_view>

#include "experiments/scenario/scenario_error.h"
#include "geometry/base/parse_decimal.h"

namespace replan::experiments {

std::vector<MovingObstaclePosition> parse_moving_positions(std::istream& in, const std::string& source) {
  constexpr std::array<std::string_view, 3> field_names = {"x", "y", "half_size"};
  std::vector<MovingObstaclePosition> positions;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    std::istringstream fields(text.substr(0, text.find('#')));
    std::vector<std::string> words;
    for (std::string word; fields >> word;) words.push_back(word);
    if (words.empty()) continue;
    if (words.size() != field_names.size()) {
      throw ScenarioError(source, line,
                          "expected 3 numbers 'x y half_size', got " + std::to_string(words.size()) + " fields");
    }
    std::array<double, 3> numbers{};
    for (std::size_t i = 0; i < numbers.size(); ++i) {
      const ParsedDecimal parsed = parse_finite_decimal(words[i]);
      if (!parsed.value) throw ScenarioError(source, line, std::string(field_names[i]) + ": " + parsed.problem);
      numbers[i] = *parsed.value;
    }
    if (!(numbers[2] > 0)) throw ScenarioError(source, line, "half_size must be > 0, got " + words[2]);
    positions.push_back({{numbers[0], numbers[1]}, numbers[2], line});
  }
  return positions;
}

std::vector<MovingObstaclePosition> read_moving_positions(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file.string(), 0, "cannot open the file");
  return parse_moving_positions(in, file.string());
}

}  // namespace replan::experiments
