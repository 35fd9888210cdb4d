#include "geometry/maps/movingai_map_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <optional>
#include <string_view>

#include "geometry/base/parse_decimal.h"
#include "geometry/maps/grid_to_boxes.h"
#include "geometry/maps/map_error.h"

namespace replan::geometry {

namespace {

// Guards against a corrupt header asking for an absurd allocation.
constexpr std::size_t max_cells = std::size_t{1} << 30;

// Lines with their numbers, Windows line ends taken off, and errors naming them.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& source) : in_(in), source_(source) {}

  bool next(std::string& text) {
    if (!std::getline(in_, text)) return false;
    ++line_;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    return true;
  }

  // The current line's number; the last line's once the input is exhausted.
  std::size_t line() const { return line_; }

  [[noreturn]] void fail(const std::string& problem) const { throw MapError(source_, line_, problem); }

 private:
  std::istream& in_;
  const std::string& source_;
  std::size_t line_ = 0;
};

bool is_blank(std::string_view text) { return text.find_first_not_of(" \t") == std::string_view::npos; }

std::vector<std::string_view> split_words(std::string_view text) {
  std::vector<std::string_view> words;
  for (std::size_t begin = text.find_first_not_of(" \t"); begin != std::string_view::npos;) {
    const std::size_t end = std::min(text.find_first_of(" \t", begin), text.size());
    words.push_back(text.substr(begin, end - begin));
    begin = text.find_first_not_of(" \t", end);
  }
  return words;
}

std::vector<std::string_view> split_tabs(std::string_view text) {
  std::vector<std::string_view> fields;
  for (std::size_t begin = 0;;) {
    const std::size_t end = text.find('\t', begin);
    fields.push_back(text.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin));
    if (end == std::string_view::npos) return fields;
    begin = end + 1;
  }
}

// The whole of `text` as a number of type T, or nothing.
template <typename T>
std::optional<T> parse_whole(std::string_view text) {
  T value{};
  const char* const end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc{} || ptr != end) return std::nullopt;
  return value;
}

std::optional<bool> cell_is_blocked(char c) {
  switch (c) {
    case '.':
    case 'G':
    case 'S':
      return false;
    case '@':
    case 'O':
    case 'T':
    case 'W':
      return true;
    default:
      return std::nullopt;
  }
}

struct GridSize {
  std::size_t width = 0;
  std::size_t height = 0;
};

GridSize parse_map_header(LineReader& lines) {
  std::string text;
  if (!lines.next(text)) lines.fail("bad header: empty file");
  const std::vector<std::string_view> type = split_words(text);
  if (type.size() != 2 || type[0] != "type") lines.fail("bad header: expected 'type octile', got '" + text + "'");
  std::optional<std::size_t> width;
  std::optional<std::size_t> height;
  while (lines.next(text)) {
    const std::vector<std::string_view> words = split_words(text);
    if (words.size() == 1 && words[0] == "map") {
      if (!height) lines.fail("bad header: 'map' before the 'height' line");
      if (!width) lines.fail("bad header: 'map' before the 'width' line");
      if (*width > max_cells / *height) {
        lines.fail("bad header: " + std::to_string(*width) + " x " + std::to_string(*height) + " cells is more than " +
                   std::to_string(max_cells));
      }
      return {*width, *height};
    }
    if (words.empty() || (words[0] != "height" && words[0] != "width")) {
      lines.fail("bad header: unexpected line '" + text + "' (expected height, width or map)");
    }
    const std::string name(words[0]);
    std::optional<std::size_t>& size = name == "height" ? height : width;
    if (size) lines.fail("bad header: duplicate " + name);
    if (words.size() != 2) {
      lines.fail("bad header: " + name + " needs 1 number, got " + std::to_string(words.size() - 1));
    }
    size = parse_whole<std::size_t>(words[1]);
    if (!size || *size == 0) {
      lines.fail("bad header: " + name + " must be a positive integer, got '" + std::string(words[1]) + "'");
    }
  }
  lines.fail("bad header: missing the 'map' line");
}

constexpr std::size_t scenario_field_count = 9;

// A scenario line's fields, which report their own errors.
class ScenarioFields {
 public:
  ScenarioFields(const LineReader& lines, std::vector<std::string_view> fields)
      : lines_(lines), fields_(std::move(fields)) {}

  [[noreturn]] void fail(std::size_t i, const std::string& expected) const {
    static constexpr std::string_view names[scenario_field_count] = {
        "bucket", "map", "width", "height", "start x", "start y", "goal x", "goal y", "optimal length"};
    lines_.fail("bad scenario: " + std::string(names[i]) + " must be " + expected + ", got '" +
                std::string(fields_[i]) + "'");
  }

  std::string_view text(std::size_t i) const { return fields_[i]; }

  int integer(std::size_t i) const {
    const std::optional<int> value = parse_whole<int>(fields_[i]);
    if (!value) fail(i, "an integer");
    return *value;
  }

  std::size_t positive(std::size_t i) const {
    const std::optional<std::size_t> value = parse_whole<std::size_t>(fields_[i]);
    if (!value || *value == 0) fail(i, "a positive integer");
    return *value;
  }

  // A cell index below `limit`, as the cell's centre coordinate.
  double cell_centre(std::size_t i, std::size_t limit) const {
    const std::optional<std::size_t> value = parse_whole<std::size_t>(fields_[i]);
    if (!value || *value >= limit) fail(i, "an integer in [0, " + std::to_string(limit) + ")");
    return static_cast<double>(*value) + 0.5;
  }

  double length(std::size_t i) const {
    const std::optional<double> value = parse_finite_decimal(fields_[i]).value;
    if (!value || *value < 0) fail(i, "a finite number >= 0");
    return *value;
  }

 private:
  const LineReader& lines_;
  std::vector<std::string_view> fields_;
};

MovingAiScenario parse_scenario(const LineReader& lines, std::string_view text) {
  std::vector<std::string_view> split = split_tabs(text);
  if (split.size() != scenario_field_count) {
    lines.fail("bad scenario: expected " + std::to_string(scenario_field_count) + " tab-separated fields, got " +
               std::to_string(split.size()));
  }
  const ScenarioFields fields(lines, std::move(split));
  MovingAiScenario scenario;
  scenario.bucket = fields.integer(0);
  if (fields.text(1).empty()) fields.fail(1, "a file name");
  scenario.map_name = std::string(fields.text(1));
  scenario.width = fields.positive(2);
  scenario.height = fields.positive(3);
  scenario.start = {fields.cell_centre(4, scenario.width), fields.cell_centre(5, scenario.height)};
  scenario.goal = {fields.cell_centre(6, scenario.width), fields.cell_centre(7, scenario.height)};
  scenario.optimal_length = fields.length(8);
  scenario.line = lines.line();
  return scenario;
}

}  // namespace

Map parse_movingai_map(std::istream& in, const std::string& source, double robot_half_size) {
  if (!(robot_half_size >= 0) || !std::isfinite(robot_half_size)) {
    throw MapError(source, 0, "robot half-size must be finite and >= 0");
  }
  LineReader lines(in, source);
  const GridSize size = parse_map_header(lines);
  OccupancyGrid grid(size.width, size.height);
  std::string text;
  for (std::size_t r = 0; r < size.height; ++r) {
    if (!lines.next(text)) {
      lines.fail("too few rows: expected " + std::to_string(size.height) + ", got " + std::to_string(r));
    }
    if (text.size() != size.width) {
      lines.fail("row " + std::to_string(r) + " has " + std::to_string(text.size()) + " cells, expected " +
                 std::to_string(size.width));
    }
    for (std::size_t c = 0; c < size.width; ++c) {
      const std::optional<bool> blocked = cell_is_blocked(text[c]);
      if (!blocked) {
        lines.fail("unknown cell character '" + std::string(1, text[c]) + "' in column " + std::to_string(c) +
                   " (expected one of . G S @ O T W)");
      }
      grid.set_blocked(c, r, *blocked);
    }
  }
  while (lines.next(text)) {
    if (!is_blank(text)) {
      lines.fail("unexpected line after the last row of the map (height " + std::to_string(size.height) + ")");
    }
  }
  Map map;
  map.bounds = {{0, 0}, {static_cast<double>(size.width), static_cast<double>(size.height)}};
  for (const Box& box : grid_to_boxes(grid, 1)) {
    map.obstacles.push_back({static_cast<ObstacleId>(map.obstacles.size()), box, ObstacleKind::static_obstacle});
  }
  map.robot_half_size = robot_half_size;
  map.source = source;
  return map;
}

Map read_movingai_map(const std::filesystem::path& path, double robot_half_size) {
  std::ifstream in(path);
  if (!in) throw MapError(path.string(), 0, "cannot open the file");
  return parse_movingai_map(in, path.string(), robot_half_size);
}

std::vector<MovingAiScenario> parse_movingai_scenarios(std::istream& in, const std::string& source) {
  LineReader lines(in, source);
  std::string text;
  bool has_text = false;
  while ((has_text = lines.next(text)) && is_blank(text)) {
  }
  if (!has_text) lines.fail("bad header: empty file, expected 'version 1'");
  const std::vector<std::string_view> version = split_words(text);
  if (version.size() != 2 || version[0] != "version" || (version[1] != "1" && version[1] != "1.0")) {
    lines.fail("bad header: expected 'version 1', got '" + text + "'");
  }
  std::vector<MovingAiScenario> scenarios;
  while (lines.next(text)) {
    if (!is_blank(text)) scenarios.push_back(parse_scenario(lines, text));
  }
  return scenarios;
}

std::vector<MovingAiScenario> read_movingai_scenarios(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw MapError(path.string(), 0, "cannot open the file");
  return parse_movingai_scenarios(in, path.string());
}

}  // namespace replan::geometry
