#include "geometry/maps/text_map_reader.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "geometry/base/parse_decimal.h"
#include "geometry/exact/box_ops.h"
#include "geometry/maps/map_error.h"

namespace replan::geometry {

namespace {

constexpr std::string_view header_keyword = "replan-map";
constexpr std::string_view supported_version = "1";

std::string expected_header() { return std::string(header_keyword) + " " + std::string(supported_version); }

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string here.
std::string format_point(Point p) {
  std::string text = "(";
  text += format_number(p.x);
  text += ", ";
  text += format_number(p.y);
  text += ")";
  return text;
}

// The whitespace-separated fields of a line, comment removed.
std::vector<std::string_view> split_fields(std::string_view line) {
  line = line.substr(0, line.find('#'));
  std::vector<std::string_view> fields;
  constexpr std::string_view blanks = " \t\r\f\v";
  for (std::size_t begin = line.find_first_not_of(blanks); begin != std::string_view::npos;) {
    const std::size_t end = std::min(line.find_first_of(blanks, begin), line.size());
    fields.push_back(line.substr(begin, end - begin));
    begin = line.find_first_not_of(blanks, end);
  }
  return fields;
}

// Where a start or goal was given, so that checks made at the end can name its line.
struct PlacedPoint {
  Point point;
  std::size_t line = 0;
};

class TextMapParser {
 public:
  explicit TextMapParser(const std::string& source) : source_(source) { map_.source = source; }

  Map parse(std::istream& in, std::optional<double> robot_half_size) {
    std::string text;
    while (std::getline(in, text)) {
      ++line_;
      const std::vector<std::string_view> fields = split_fields(text);
      if (fields.empty()) continue;
      if (!header_seen_) {
        parse_header(fields);
      } else {
        parse_statement(fields);
      }
    }
    if (!header_seen_) fail(line_, "missing header '" + expected_header() + "' (empty file)");
    if (bounds_line_ == 0) fail(line_, "missing 'bounds' line (is the file truncated?)");
    if (robot_half_size) {
      check_robot_half_size(*robot_half_size, line_for_override);
      map_.robot_half_size = *robot_half_size;
    }
    if (start_) {
      check_free("start", *start_);
      map_.start = start_->point;
    }
    if (goal_) {
      check_free("goal", *goal_);
      map_.goal = goal_->point;
    }
    return std::move(map_);
  }

 private:
  // The line reported for a problem with a robot half-size given by the caller.
  static constexpr std::size_t line_for_override = 0;

  [[noreturn]] void fail(std::size_t line, const std::string& problem) const { throw MapError(source_, line, problem); }

  void parse_header(const std::vector<std::string_view>& fields) {
    if (fields[0] != header_keyword) {
      fail(line_,
           "missing header: the first line must be '" + expected_header() + "', got '" + std::string(fields[0]) + "'");
    }
    if (fields.size() != 2) {
      fail(line_, std::string(header_keyword) + " needs 1 version number, got " + std::to_string(fields.size() - 1));
    }
    if (fields[1] != supported_version) {
      fail(line_, "unsupported version '" + std::string(fields[1]) + "' (this reader reads version " +
                      std::string(supported_version) + ")");
    }
    header_seen_ = true;
  }

  void parse_statement(const std::vector<std::string_view>& fields) {
    const std::string_view keyword = fields[0];
    if (keyword == "bounds") {
      parse_bounds(fields);
    } else if (keyword == "robot") {
      parse_robot(fields);
    } else if (keyword == "start") {
      parse_point(fields, start_);
    } else if (keyword == "goal") {
      parse_point(fields, goal_);
    } else if (keyword == "rect") {
      parse_obstacle(fields, ObstacleKind::static_obstacle);
    } else if (keyword == "hidden") {
      parse_obstacle(fields, ObstacleKind::hidden);
    } else if (keyword == header_keyword) {
      fail(line_, "duplicate header '" + std::string(header_keyword) + "'");
    } else {
      fail(line_,
           "unknown keyword '" + std::string(keyword) + "' (expected bounds, robot, start, goal, rect or hidden)");
    }
  }

  // The numbers after the keyword, exactly `count` of them, each finite.
  template <std::size_t count>
  std::array<double, count> numbers(const std::vector<std::string_view>& fields) const {
    const std::string keyword(fields[0]);
    if (fields.size() - 1 != count) {
      fail(line_, keyword + " needs " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got " +
                      std::to_string(fields.size() - 1));
    }
    std::array<double, count> values{};
    for (std::size_t i = 0; i < count; ++i) {
      const ParsedDecimal parsed = parse_finite_decimal(fields[i + 1]);
      if (!parsed.value) fail(line_, keyword + ": " + parsed.problem);
      values[i] = *parsed.value;
    }
    return values;
  }

  void reject_duplicate(std::string_view keyword, std::size_t first_line) const {
    if (first_line != 0) {
      fail(line_, "duplicate " + std::string(keyword) + " (first given on line " + std::to_string(first_line) + ")");
    }
  }

  void parse_bounds(const std::vector<std::string_view>& fields) {
    reject_duplicate("bounds", bounds_line_);
    const auto [width, height] = numbers<2>(fields);
    if (!(width > 0)) fail(line_, "bounds width must be positive, got " + std::string(fields[1]));
    if (!(height > 0)) fail(line_, "bounds height must be positive, got " + std::string(fields[2]));
    map_.bounds = {{0, 0}, {width, height}};
    bounds_line_ = line_;
  }

  void check_robot_half_size(double half_size, std::size_t line) const {
    if (!(half_size >= 0) || !std::isfinite(half_size)) {
      fail(line, "robot half-size must be finite and >= 0, got " + format_number(half_size));
    }
  }

  void parse_robot(const std::vector<std::string_view>& fields) {
    reject_duplicate("robot", robot_line_);
    const auto [half_size] = numbers<1>(fields);
    check_robot_half_size(half_size, line_);
    map_.robot_half_size = half_size;
    robot_line_ = line_;
  }

  void parse_point(const std::vector<std::string_view>& fields, std::optional<PlacedPoint>& placed) {
    if (placed) reject_duplicate(fields[0], placed->line);
    const auto [x, y] = numbers<2>(fields);
    placed = PlacedPoint{{x, y}, line_};
  }

  void parse_obstacle(const std::vector<std::string_view>& fields, ObstacleKind kind) {
    const auto [xmin, ymin, xmax, ymax] = numbers<4>(fields);
    const std::string keyword(fields[0]);
    if (xmax < xmin) {
      fail(line_,
           keyword + " has negative width: xmax " + std::string(fields[3]) + " < xmin " + std::string(fields[1]));
    }
    if (ymax < ymin) {
      fail(line_,
           keyword + " has negative height: ymax " + std::string(fields[4]) + " < ymin " + std::string(fields[2]));
    }
    map_.obstacles.push_back({static_cast<ObstacleId>(map_.obstacles.size()), {{xmin, ymin}, {xmax, ymax}}, kind});
    obstacle_lines_.push_back(line_);
  }

  void check_free(const std::string& what, const PlacedPoint& placed) const {
    // The robot must lie inside the map, not touch its boundary: the open, deflated bounds.
    const Box centre_bounds = deflate(map_.bounds, map_.robot_half_size);
    const Point p = placed.point;
    if (!(centre_bounds.min.x < p.x && p.x < centre_bounds.max.x && centre_bounds.min.y < p.y &&
          p.y < centre_bounds.max.y)) {
      fail(placed.line, what + " " + format_point(p) + " puts the robot outside the bounds [0, " +
                            format_number(map_.bounds.max.x) + "] x [0, " + format_number(map_.bounds.max.y) +
                            "] or on their edge");
    }
    for (const Obstacle& obstacle : map_.obstacles) {
      if (!contains(inflate(obstacle.box, map_.robot_half_size), placed.point)) continue;
      const std::string inflation = map_.robot_half_size > 0
                                        ? " inflated by the robot half-size " + format_number(map_.robot_half_size)
                                        : std::string();
      fail(placed.line, what + " " + format_point(placed.point) + " is inside " +
                            std::string(to_string(obstacle.kind)) + " obstacle " + std::to_string(obstacle.id) +
                            " (line " + std::to_string(obstacle_lines_[obstacle.id]) + ")" + inflation);
    }
  }

  const std::string& source_;
  Map map_;
  std::size_t line_ = 0;
  bool header_seen_ = false;
  std::size_t bounds_line_ = 0;
  std::size_t robot_line_ = 0;
  std::optional<PlacedPoint> start_;
  std::optional<PlacedPoint> goal_;
  std::vector<std::size_t> obstacle_lines_;
};

}  // namespace

Map parse_text_map(std::istream& in, const std::string& source, std::optional<double> robot_half_size) {
  return TextMapParser(source).parse(in, robot_half_size);
}

Map read_text_map(const std::filesystem::path& path, std::optional<double> robot_half_size) {
  std::ifstream in(path);
  if (!in) throw MapError(path.string(), 0, "cannot open the file");
  return parse_text_map(in, path.string(), robot_half_size);
}

void write_text_map(const Map& map, std::ostream& out) {
  // Checked before writing anything, so a refused map leaves no half-written file.
  if (map.bounds.min != Point{0, 0}) throw std::invalid_argument("a text map's bounds must start at the origin");
  for (std::size_t i = 0; i < map.obstacles.size(); ++i) {
    if (map.obstacles[i].id != i) throw std::invalid_argument("a text map's obstacle ids must equal their index");
    if (map.obstacles[i].kind == ObstacleKind::moving) {
      throw std::invalid_argument("a text map holds no moving obstacles");
    }
  }
  out << header_keyword << ' ' << supported_version << '\n';
  out << "bounds " << format_number(map.bounds.max.x) << ' ' << format_number(map.bounds.max.y) << '\n';
  out << "robot " << format_number(map.robot_half_size) << '\n';
  if (map.start) out << "start " << format_number(map.start->x) << ' ' << format_number(map.start->y) << '\n';
  if (map.goal) out << "goal " << format_number(map.goal->x) << ' ' << format_number(map.goal->y) << '\n';
  for (const Obstacle& obstacle : map.obstacles) {
    out << (obstacle.kind == ObstacleKind::hidden ? "hidden " : "rect ") << format_number(obstacle.box.min.x) << ' '
        << format_number(obstacle.box.min.y) << ' ' << format_number(obstacle.box.max.x) << ' '
        << format_number(obstacle.box.max.y) << '\n';
  }
}

}  // namespace replan::geometry
