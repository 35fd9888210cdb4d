// The SVG writer: its output parsed back by a strict minimal XML reader, and the polyline
// simplification it applies to trails.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "experiments/sim/svg_writer.h"
#include "geometry/maps/map_reader.h"

namespace {

using namespace replan::experiments;
using namespace replan::geometry;

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<XmlElement> children;
  std::string text;  // character data directly inside, entities decoded
};

// Reads the XML subset the writer may produce (prolog, elements, double-quoted attributes,
// character data, the five predefined entities) and throws on anything else: unbalanced or
// mismatched tags, repeated attributes, a raw '<' or '&', content after the root.
class XmlReader {
 public:
  explicit XmlReader(std::string text) : text_(std::move(text)) {}

  XmlElement read_document() {
    if (text_.compare(0, 5, "<?xml") == 0) position_ = expect_after("?>", "an unterminated prolog");
    skip_whitespace();
    XmlElement root = read_element();
    skip_whitespace();
    if (position_ != text_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error("at " + std::to_string(position_) + ": " + problem);
  }

  std::size_t expect_after(const std::string& terminator, const std::string& problem) const {
    const std::size_t found = text_.find(terminator, position_);
    if (found == std::string::npos) fail(problem);
    return found + terminator.size();
  }

  bool at_end() const { return position_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[position_]; }

  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++position_;
  }

  void skip_whitespace() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(peek()))) ++position_;
  }

  std::string read_name() {
    const std::size_t begin = position_;
    while (!at_end() &&
           (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '-' || peek() == ':' || peek() == '_')) {
      ++position_;
    }
    if (position_ == begin) fail("expected a name");
    return text_.substr(begin, position_ - begin);
  }

  // Character data up to `stop`, with entities decoded.
  std::string read_characters(char stop) {
    static const std::map<std::string, char> entities{
        {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
    std::string characters;
    while (!at_end() && peek() != stop) {
      if (peek() == '<') fail("a raw '<' in character data");
      if (peek() == '&') {
        const std::size_t semicolon = text_.find(';', position_);
        if (semicolon == std::string::npos) fail("an unterminated entity");
        const auto entity = entities.find(text_.substr(position_ + 1, semicolon - position_ - 1));
        if (entity == entities.end()) fail("an unknown entity");
        characters += entity->second;
        position_ = semicolon + 1;
      } else {
        characters += text_[position_++];
      }
    }
    return characters;
  }

  XmlElement read_element() {
    expect('<');
    XmlElement element;
    element.name = read_name();
    for (;;) {
      skip_whitespace();
      if (peek() == '/') {
        ++position_;
        expect('>');
        return element;
      }
      if (peek() == '>') break;
      const std::string name = read_name();
      expect('=');
      expect('"');
      std::string value = read_characters('"');
      expect('"');
      if (!element.attributes.emplace(name, std::move(value)).second) fail("a repeated attribute " + name);
    }
    expect('>');
    for (;;) {
      element.text += read_characters('<');
      if (at_end()) fail("an unclosed <" + element.name + ">");
      if (text_.compare(position_, 2, "</") == 0) {
        position_ += 2;
        if (read_name() != element.name) fail("a closing tag that does not match <" + element.name + ">");
        skip_whitespace();
        expect('>');
        return element;
      }
      element.children.push_back(read_element());
    }
  }

  std::string text_;
  std::size_t position_ = 0;
};

XmlElement parse_xml(const std::string& text) { return XmlReader(text).read_document(); }

const XmlElement* find_by_id(const XmlElement& element, const std::string& id) {
  const auto found = element.attributes.find("id");
  if (found != element.attributes.end() && found->second == id) return &element;
  for (const XmlElement& child : element.children) {
    if (const XmlElement* match = find_by_id(child, id)) return match;
  }
  return nullptr;
}

std::size_t children_named(const XmlElement* element, const std::string& name) {
  if (element == nullptr) return 0;
  return std::count_if(element->children.begin(), element->children.end(),
                       [&](const XmlElement& child) { return child.name == name; });
}

// Every run of digits, with its sign and decimal point.
std::vector<std::string> numbers_in(const std::string& text) {
  std::vector<std::string> numbers;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) continue;
    std::size_t begin = i > 0 && text[i - 1] == '-' ? i - 1 : i;
    while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
    numbers.push_back(text.substr(begin, i - begin));
  }
  return numbers;
}

std::string render(const RunPicture& picture) {
  std::ostringstream out;
  replan::experiments::write_svg(picture, out);
  return out.str();
}

// A 200 x 100 map: a wall, a sensed hidden block (id 1) and an unsensed one (id 2).
Map small_map() {
  Map map;
  map.bounds = {{0, 0}, {200, 100}};
  map.obstacles = {{0, {{50, 0}, {51, 60}}, ObstacleKind::static_obstacle},
                   {1, {{100, 20}, {120, 40}}, ObstacleKind::hidden},
                   {2, {{140, 60}, {160, 80}}, ObstacleKind::hidden},
                   {3, {{0, 80}, {30, 81}}, ObstacleKind::static_obstacle}};
  return map;
}

RunPicture full_picture(const Map& map) {
  RunPicture picture;
  picture.title = "RRT & co <test>";
  picture.map = &map;
  picture.revealed = {false, true};  // id 2 is beyond the vector: never sensed
  picture.robot_half_size = 5;
  picture.start = {10, 10};
  picture.goal = {190, 90};
  picture.robot_path = {{10, 10}, {40, 70}, {90, 70}};
  picture.moving_half_size = 5;
  picture.moving_trails = {{{20, 20}, {25, 25}, {30, 20}}, {{150, 10}, {160, 10}}, {{70, 50}, {70, 40}}};
  picture.final_plan = {{90, 70}, {190, 90}};
  picture.tree_edges = {{{10, 10}, {40, 70}}, {{40, 70}, {90, 70}}};
  picture.contacts = {{100, 30}};
  return picture;
}

}  // namespace

TEST_CASE("the reader used here rejects malformed XML", "[svg]") {
  CHECK_NOTHROW(parse_xml("<?xml version=\"1.0\"?>\n<a x=\"1\"><b/>t &amp; u</a>\n"));
  CHECK_THROWS(parse_xml("<a><b></a></b>"));
  CHECK_THROWS(parse_xml("<a><b></a>"));
  CHECK_THROWS(parse_xml("<a x=\"1\" x=\"2\"/>"));
  CHECK_THROWS(parse_xml("<a>1 < 2</a>"));
  CHECK_THROWS(parse_xml("<a>R&D</a>"));
  CHECK_THROWS(parse_xml("<a/><b/>"));
}

TEST_CASE("a full picture is well-formed SVG over the map's bounds", "[svg]") {
  const Map map = small_map();
  const XmlElement svg = parse_xml(render(full_picture(map)));
  CHECK(svg.name == "svg");
  CHECK(svg.attributes.at("xmlns") == "http://www.w3.org/2000/svg");
  // The map, then the legend's strip: six lines of 1.6 letters and one letter of margin,
  // a letter being 200 / 80 = 2.5 units: 26.5 units.
  CHECK(svg.attributes.at("viewBox") == "0 0 200 126.5");
  CHECK(svg.attributes.at("width") == "200");
  CHECK(svg.attributes.at("height") == "126.5");
  REQUIRE(children_named(&svg, "title") == 1);
  CHECK(std::find_if(svg.children.begin(), svg.children.end(), [](const XmlElement& e) {
          return e.name == "title";
        })->text == "RRT & co <test>");
  for (const char* id :
       {"background", "tree", "moving-trails", "walls", "hidden-revealed", "hidden-unrevealed", "robot-path",
        "final-plan", "moving-obstacles", "start", "goal", "robot", "contacts", "legend"}) {
    INFO(id);
    CHECK(find_by_id(svg, id) != nullptr);
  }
}

TEST_CASE("a viewBox not at the origin is the bounds too", "[svg]") {
  Map map;
  map.bounds = {{-10.5, 20}, {89.5, 70}};
  RunPicture picture;
  picture.map = &map;
  // 50 units of map and 10.6 letters of 100 / 80 units of legend.
  CHECK(parse_xml(render(picture)).attributes.at("viewBox") == "-10.5 20 100 63.25");
}

TEST_CASE("the legend names every mark, with the obstacles' sizes, below the map", "[svg]") {
  const Map map = small_map();
  const XmlElement svg = parse_xml(render(full_picture(map)));
  const XmlElement* legend = find_by_id(svg, "legend");
  REQUIRE(legend != nullptr);
  std::vector<std::string> texts;
  for (const XmlElement& child : legend->children) {
    if (child.name == "text") texts.push_back(child.text);
    // Nothing of the legend covers the map: everything starts at or below its bottom, y = 100.
    for (const char* y : {"y", "cy"}) {
      if (child.attributes.count(y)) CHECK(std::stod(child.attributes.at(y)) >= 100);
    }
  }
  const auto has = [&](const std::string& words) {
    return std::any_of(texts.begin(), texts.end(),
                       [&](const std::string& t) { return t.find(words) != std::string::npos; });
  };
  CHECK(texts.size() == 12);
  CHECK(has("moving obstacle at the end, 10 x 10 units"));
  CHECK(has("robot at the end, 10 x 10 units"));
  CHECK(has("hidden obstacle the robot sensed"));
  CHECK(has("hidden obstacle never sensed"));
  CHECK(has("contact"));
  CHECK(has("goal"));
  CHECK(has("planner's tree"));
}

TEST_CASE("every moving obstacle is a square at its last position with a trail", "[svg]") {
  const Map map = small_map();
  const XmlElement svg = parse_xml(render(full_picture(map)));
  const XmlElement* squares = find_by_id(svg, "moving-obstacles");
  REQUIRE(children_named(squares, "rect") == 3);
  CHECK(children_named(find_by_id(svg, "moving-trails"), "polyline") == 3);
  const auto& last = squares->children.front().attributes;  // the first trail ends at (30, 20)
  CHECK(last.at("x") == "25");
  CHECK(last.at("y") == "15");
  CHECK(last.at("width") == "10");
  CHECK(last.at("height") == "10");
}

TEST_CASE("walls are one path with a closed sub-path per static rectangle", "[svg]") {
  const Map map = small_map();
  const XmlElement svg = parse_xml(render(full_picture(map)));
  const XmlElement* walls = find_by_id(svg, "walls");
  REQUIRE(walls != nullptr);
  CHECK(walls->name == "path");
  CHECK(walls->attributes.at("d") == "M50 0h1v60h-1zM0 80h30v1h-30z");
}

TEST_CASE("tree edges are one path that moves only where a branch starts", "[svg]") {
  const Map map = small_map();
  RunPicture picture = full_picture(map);
  picture.tree_edges.push_back({{40, 70}, {40, 90.5}});
  const XmlElement svg = parse_xml(render(picture));
  const XmlElement* tree = find_by_id(svg, "tree");
  REQUIRE(tree != nullptr);
  CHECK(tree->attributes.at("d") == "M10 10L40 70L90 70M40 70L40 90.5");
}

TEST_CASE("sensed and unsensed hidden obstacles are styled differently", "[svg]") {
  const Map map = small_map();
  const XmlElement svg = parse_xml(render(full_picture(map)));
  const XmlElement* sensed = find_by_id(svg, "hidden-revealed");
  const XmlElement* unsensed = find_by_id(svg, "hidden-unrevealed");
  REQUIRE(children_named(sensed, "rect") == 1);
  REQUIRE(children_named(unsensed, "rect") == 1);
  CHECK(sensed->children.front().attributes.at("x") == "100");
  CHECK(unsensed->children.front().attributes.at("x") == "140");
  CHECK(sensed->attributes.at("fill") != "none");
  CHECK(unsensed->attributes.at("fill") == "none");
  CHECK(unsensed->attributes.count("stroke-dasharray") == 1);
}

TEST_CASE("a picture with nothing but the map is still valid", "[svg]") {
  Map map;
  map.bounds = {{0, 0}, {100, 100}};
  RunPicture picture;
  picture.map = &map;
  picture.goal = {90, 90};
  const XmlElement svg = parse_xml(render(picture));
  for (const char* id : {"tree", "moving-trails", "walls", "hidden-revealed", "hidden-unrevealed", "robot-path",
                         "final-plan", "moving-obstacles", "contacts"}) {
    INFO(id);
    CHECK(find_by_id(svg, id) == nullptr);
  }
  // With no path the robot stands at the start; a point robot is still drawn visibly.
  const XmlElement* robot = find_by_id(svg, "robot");
  REQUIRE(robot != nullptr);
  CHECK(std::stod(robot->attributes.at("width")) > 0);
  CHECK(std::stod(robot->attributes.at("x")) < 0);
  CHECK(find_by_id(svg, "goal")->attributes.at("d") == "M85 90h10M90 85v10");
}

TEST_CASE("one-position trails give a square but no trail line", "[svg]") {
  const Map map = small_map();
  RunPicture picture = full_picture(map);
  picture.moving_trails = {{{20, 20}}, {}};
  const XmlElement svg = parse_xml(render(picture));
  CHECK(children_named(find_by_id(svg, "moving-obstacles"), "rect") == 1);
  CHECK(find_by_id(svg, "moving-trails") == nullptr);
}

TEST_CASE("numbers have at most two decimals and no trailing zeros", "[svg]") {
  const Map map = small_map();
  RunPicture picture = full_picture(map);
  picture.robot_path = {{10, 10}, {12.3456, 40.1}, {0.996, 70.004}, {-0.001, 99.5}};
  const std::string svg = render(picture);
  CHECK(find_by_id(parse_xml(svg), "robot-path")->attributes.at("points") == "10,10 12.35,40.1 1,70 0,99.5");
  for (const std::string& number : numbers_in(svg.substr(svg.find("<svg")))) {  // past version="1.0"
    INFO(number);
    CHECK(number != "-0");
    const std::size_t point = number.find('.');
    if (point == std::string::npos) continue;
    CHECK(number.size() - point - 1 <= 2);
    CHECK(number.back() != '0');
  }
}

TEST_CASE("simplifying keeps the endpoints and the turns, drops near-duplicates", "[svg]") {
  const double tolerance = replan::experiments::drawing_tolerance;
  CHECK(simplify_polyline({}, tolerance).empty());
  CHECK(simplify_polyline({{1, 2}}, tolerance) == std::vector<Point>{{1, 2}});

  SECTION("a slow straight run keeps its ends only") {
    std::vector<Point> run;
    for (int tick = 0; tick <= 6000; ++tick) run.push_back({0.1 * tick, 5 + 0.01 * tick});
    CHECK(simplify_polyline(run, tolerance) == std::vector<Point>{run.front(), run.back()});
  }
  SECTION("jitter around a corner collapses onto the corner") {
    const std::vector<Point> path{{0, 0}, {0.2, 0.1}, {10, 0}, {10.1, 0.2}, {10, 0.1}, {10, 10}, {10.2, 10}};
    CHECK(simplify_polyline(path, tolerance) == std::vector<Point>{{0, 0}, {10, 0}, {10.2, 10}});
  }
  SECTION("a path that doubles back keeps its turning point") {
    const std::vector<Point> path{{0, 0}, {5, 0}, {10, 0}, {5, 0}, {2, 0}};
    CHECK(simplify_polyline(path, tolerance) == std::vector<Point>{{0, 0}, {10, 0}, {2, 0}});
  }
  SECTION("a closed loop keeps its far points") {
    const std::vector<Point> loop{{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}};
    CHECK(simplify_polyline(loop, tolerance) == loop);
  }
  SECTION("every dropped point is within the tolerance of the kept line") {
    std::vector<Point> wiggle;
    for (int i = 0; i <= 400; ++i) wiggle.push_back({0.25 * i, 3 * std::sin(0.05 * i)});
    const std::vector<Point> kept = simplify_polyline(wiggle, tolerance);
    CHECK(kept.size() < wiggle.size() / 4);
    for (const Point& p : wiggle) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i + 1 < kept.size(); ++i) {
        const Point a = kept[i], b = kept[i + 1];
        const double t = std::clamp(((p.x - a.x) * (b.x - a.x) + (p.y - a.y) * (b.y - a.y)) /
                                        ((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y)),
                                    0.0, 1.0);
        nearest = std::min(nearest, std::hypot(p.x - a.x - t * (b.x - a.x), p.y - a.y - t * (b.y - a.y)));
      }
      CHECK(nearest <= tolerance);
    }
  }
}

TEST_CASE("a five-minute picture of map 2 stays small", "[svg]") {
  const Map map = replan::geometry::read_map(std::filesystem::path(REPLAN_SOURCE_DIR) / "data" / "maps" / "800.rmap");
  RunPicture picture;
  picture.map = &map;
  picture.robot_half_size = map.robot_half_size;
  picture.moving_half_size = 5;
  // 30 obstacles bouncing across the map for 6000 ticks, turning every 20 ticks.
  for (int obstacle = 0; obstacle < 30; ++obstacle) {
    std::vector<Point> trail;
    Point position{100.0 + 20 * obstacle, 300};
    for (int tick = 0; tick < 6000; ++tick) {
      const double heading = obstacle + tick / 20;
      position = {position.x + 3 * std::cos(heading), position.y + 3 * std::sin(heading)};
      trail.push_back(position);
    }
    picture.moving_trails.push_back(trail);
  }
  const std::string svg = render(picture);
  CHECK_NOTHROW(parse_xml(svg));
  CHECK(svg.size() < 1'000'000);
}
