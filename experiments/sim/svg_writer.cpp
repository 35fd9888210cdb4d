#include "experiments/sim/svg_writer.h"

#include <algorithm>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>

#include "experiments/sim/drawing_number.h"

namespace replan::experiments {

namespace {

using geometry::Box;
using geometry::ObstacleKind;
using geometry::Point;

// The thesis's figures' colours, sampled from their pixels, where they show well on white.
constexpr std::string_view wall_colour = "#000000";
constexpr std::string_view robot_colour = "#00c000";
constexpr std::string_view moving_colour = "#9898f8";
constexpr std::string_view hidden_colour = "#f8fc00";
// The figures have no such marks; these are chosen to read against white and each other.
constexpr std::string_view goal_colour = "#4040f0";              // the figures' #9898f8 is faint on white
constexpr std::string_view unsensed_outline_colour = "#d0c000";  // pure yellow vanishes on white
constexpr std::string_view trail_colour = "#c8c8fc";
constexpr std::string_view plan_colour = "#006000";
constexpr std::string_view tree_colour = "#c0c0c0";
constexpr std::string_view contact_colour = "#e00000";

// The thesis's goal cross is two 10-pixel strokes.
constexpr double goal_cross_half_length = 5;
constexpr double contact_radius = 4;
// A point robot (half-size 0) is still drawn as a square one can see.
constexpr double smallest_marker_half_size = 2;

// The legend is a strip below the map in two columns, its letters a 80th of the map's width
// (10 units on the thesis's 800-wide maps), so it reads the same at any map size.
constexpr double legend_letters_per_width = 80;
constexpr std::size_t legend_rows = 6;
constexpr double legend_line_spacing = 1.6;  // in letter heights

double legend_letter(const Box& bounds) { return bounds.width() / legend_letters_per_width; }
double legend_height(const Box& bounds) {
  return (legend_line_spacing * static_cast<double>(legend_rows) + 1) * legend_letter(bounds);
}

std::string escape_xml(std::string_view text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

double squared_distance(Point a, Point b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

// To the segment, not its line, so a path that doubles back on itself keeps its turn.
double squared_distance_to_segment(Point p, Point source, Point target) {
  const double dx = target.x - source.x, dy = target.y - source.y;
  const double length_squared = dx * dx + dy * dy;
  if (length_squared == 0) return squared_distance(p, source);
  const double t = std::clamp(((p.x - source.x) * dx + (p.y - source.y) * dy) / length_squared, 0.0, 1.0);
  return squared_distance(p, {source.x + t * dx, source.y + t * dy});
}

void write_box_attributes(const Box& box, std::ostream& out) {
  out << " x=\"" << drawing_number(box.min.x) << "\" y=\"" << drawing_number(box.min.y) << "\" width=\""
      << drawing_number(box.width()) << "\" height=\"" << drawing_number(box.height()) << '"';
}

Box square_around(Point centre, double half_size) {
  const double h = std::max(half_size, smallest_marker_half_size);
  return {{centre.x - h, centre.y - h}, {centre.x + h, centre.y + h}};
}

void write_points_attribute(const std::vector<Point>& points, std::ostream& out) {
  out << " points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) {
    out << (i == 0 ? "" : " ") << drawing_number(points[i].x) << ',' << drawing_number(points[i].y);
  }
  out << '"';
}

void write_header(const RunPicture& picture, std::ostream& out) {
  const Box& bounds = picture.map->bounds;
  const std::string width = drawing_number(bounds.width()),
                    height = drawing_number(bounds.height() + legend_height(bounds));
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << drawing_number(bounds.min.x) << ' '
      << drawing_number(bounds.min.y) << ' ' << width << ' ' << height << "\" width=\"" << width << "\" height=\""
      << height << "\">\n"
      << "<title>" << escape_xml(picture.title) << "</title>\n"
      << "<rect id=\"background\"";
  write_box_attributes(bounds, out);
  // Outlined like the thesis's figures, so the map's edge shows where the picture has no wall.
  out << " fill=\"#ffffff\" stroke=\"" << wall_colour << "\" stroke-width=\"1\"/>\n";
}

// One path for every edge: a tree has thousands, and one element each would bloat the file.
// An edge that starts where the last one ended, as a growing branch does, needs no move.
void write_tree(const std::vector<geometry::Segment>& edges, std::ostream& out) {
  if (edges.empty()) return;
  out << "<path id=\"tree\" fill=\"none\" stroke=\"" << tree_colour << "\" stroke-width=\"0.5\" d=\"";
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (i == 0 || edges[i].source != edges[i - 1].target) {
      out << 'M' << drawing_number(edges[i].source.x) << ' ' << drawing_number(edges[i].source.y);
    }
    out << 'L' << drawing_number(edges[i].target.x) << ' ' << drawing_number(edges[i].target.y);
  }
  out << "\"/>\n";
}

void write_moving_trails(const RunPicture& picture, std::ostream& out) {
  std::vector<std::vector<Point>> trails;
  for (const auto& trail : picture.moving_trails) {
    if (trail.size() >= 2) trails.push_back(simplify_polyline(trail, drawing_tolerance));
  }
  if (trails.empty()) return;
  out << "<g id=\"moving-trails\" fill=\"none\" stroke=\"" << trail_colour << "\" stroke-width=\"0.75\">\n";
  for (const auto& trail : trails) {
    out << "<polyline";
    write_points_attribute(trail, out);
    out << "/>\n";
  }
  out << "</g>\n";
}

// One path of closed sub-paths: map 2 has about 1500 rectangles. They all wind the same way,
// so the nonzero rule fills their union even where they overlap.
void write_walls(const geometry::Map& map, std::ostream& out) {
  std::string path;
  for (const geometry::Obstacle& obstacle : map.obstacles) {
    if (obstacle.kind != ObstacleKind::static_obstacle) continue;
    const Box& box = obstacle.box;
    path += 'M' + drawing_number(box.min.x) + ' ' + drawing_number(box.min.y) + 'h' + drawing_number(box.width()) +
            'v' + drawing_number(box.height()) + 'h' + drawing_number(-box.width()) + 'z';
  }
  if (path.empty()) return;
  out << "<path id=\"walls\" fill=\"" << wall_colour << "\" d=\"" << path << "\"/>\n";
}

bool is_revealed(const RunPicture& picture, geometry::ObstacleId id) {
  return id < picture.revealed.size() && picture.revealed[id];
}

std::vector<Box> hidden_boxes(const RunPicture& picture, bool revealed) {
  std::vector<Box> boxes;
  for (const geometry::Obstacle& obstacle : picture.map->obstacles) {
    if (obstacle.kind == ObstacleKind::hidden && is_revealed(picture, obstacle.id) == revealed) {
      boxes.push_back(obstacle.box);
    }
  }
  return boxes;
}

// `attributes` style the group, so each rectangle carries its geometry only.
void write_rect_group(std::string_view id, const std::string& attributes, const std::vector<Box>& boxes,
                      std::ostream& out) {
  if (boxes.empty()) return;
  out << "<g id=\"" << id << "\" " << attributes << ">\n";
  for (const Box& box : boxes) {
    out << "<rect";
    write_box_attributes(box, out);
    out << "/>\n";
  }
  out << "</g>\n";
}

// Sensed hidden obstacles are filled as in the thesis; unsensed ones are only outlined, so
// the picture shows what the robot never saw without pretending it did.
void write_hidden_obstacles(const RunPicture& picture, std::ostream& out) {
  write_rect_group("hidden-revealed", "fill=\"" + std::string(hidden_colour) + '"', hidden_boxes(picture, true), out);
  write_rect_group("hidden-unrevealed",
                   "fill=\"none\" stroke=\"" + std::string(unsensed_outline_colour) +
                       "\" stroke-width=\"1\" stroke-dasharray=\"4 3\"",
                   hidden_boxes(picture, false), out);
}

void write_polyline(std::string_view id, const std::vector<Point>& points, const std::string& attributes,
                    std::ostream& out) {
  if (points.size() < 2) return;
  out << "<polyline id=\"" << id << "\" fill=\"none\" " << attributes;
  write_points_attribute(points, out);
  out << "/>\n";
}

// Each at its last position; the trails show where they have been.
void write_moving_obstacles(const RunPicture& picture, std::ostream& out) {
  std::vector<Box> squares;
  for (const auto& trail : picture.moving_trails) {
    if (!trail.empty()) squares.push_back(square_around(trail.back(), picture.moving_half_size));
  }
  write_rect_group("moving-obstacles", "fill=\"" + std::string(moving_colour) + '"', squares, out);
}

void write_markers(const RunPicture& picture, std::ostream& out) {
  out << "<rect id=\"start\"";
  write_box_attributes(square_around(picture.start, picture.robot_half_size), out);
  out << " fill=\"none\" stroke=\"" << robot_colour << "\" stroke-width=\"1\"/>\n";

  const Point goal = picture.goal;
  out << "<path id=\"goal\" fill=\"none\" stroke=\"" << goal_colour << "\" stroke-width=\"1.5\" d=\"M"
      << drawing_number(goal.x - goal_cross_half_length) << ' ' << drawing_number(goal.y) << 'h'
      << drawing_number(2 * goal_cross_half_length) << 'M' << drawing_number(goal.x) << ' '
      << drawing_number(goal.y - goal_cross_half_length) << 'v' << drawing_number(2 * goal_cross_half_length)
      << "\"/>\n";

  const Point robot = picture.robot_path.empty() ? picture.start : picture.robot_path.back();
  out << "<rect id=\"robot\"";
  write_box_attributes(square_around(robot, picture.robot_half_size), out);
  out << " fill=\"" << robot_colour << "\"/>\n";
}

void write_contacts(const std::vector<Point>& contacts, std::ostream& out) {
  if (contacts.empty()) return;
  out << "<g id=\"contacts\" fill=\"none\" stroke=\"" << contact_colour << "\" stroke-width=\"1.5\">\n";
  for (const Point& contact : contacts) {
    out << "<circle cx=\"" << drawing_number(contact.x) << "\" cy=\"" << drawing_number(contact.y) << "\" r=\""
        << drawing_number(contact_radius) << "\"/>\n";
  }
  out << "</g>\n";
}

// What each mark of the picture means, with a sample drawn as in the picture.
void write_legend(const RunPicture& picture, std::ostream& out) {
  const Box& bounds = picture.map->bounds;
  const double u = legend_letter(bounds);
  const std::string moving_side = drawing_number(2 * picture.moving_half_size);
  const std::string robot_side = drawing_number(2 * picture.robot_half_size);
  const std::string fill = "fill=\"";
  const std::string line = "fill=\"none\" stroke-width=\"" + drawing_number(0.25 * u) + "\" stroke=\"";
  enum class Sample { box, line, cross, ring };
  struct Entry {
    Sample sample;
    std::string style;
    std::string text;
  };
  const std::vector<Entry> entries{
      {Sample::box, fill + std::string(wall_colour) + '"', "wall (known from the start)"},
      {Sample::box, fill + std::string(hidden_colour) + '"', "hidden obstacle the robot sensed"},
      {Sample::box, line + std::string(unsensed_outline_colour) + "\" stroke-dasharray=\"2 1\"",
       "hidden obstacle never sensed"},
      {Sample::box, fill + std::string(moving_colour) + '"',
       "moving obstacle at the end, " + moving_side + " x " + moving_side + " units"},
      {Sample::line, line + std::string(trail_colour) + '"', "where the moving obstacles went"},
      {Sample::box, fill + std::string(robot_colour) + '"',
       "robot at the end, " + robot_side + " x " + robot_side + " units"},
      {Sample::box, line + std::string(robot_colour) + '"', "the robot's start"},
      {Sample::line, line + std::string(robot_colour) + '"', "path the robot drove"},
      {Sample::line, line + std::string(plan_colour) + "\" stroke-dasharray=\"3 2\"", "planner's last path"},
      {Sample::line, line + std::string(tree_colour) + '"', "planner's tree at the end"},
      {Sample::cross, line + std::string(goal_colour) + '"', "goal"},
      {Sample::ring, line + std::string(contact_colour) + '"', "contact: the robot touched an obstacle"},
  };
  out << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"" << drawing_number(u) << "\">\n<rect x=\""
      << drawing_number(bounds.min.x) << "\" y=\"" << drawing_number(bounds.max.y) << "\" width=\""
      << drawing_number(bounds.width()) << "\" height=\"" << drawing_number(legend_height(bounds))
      << "\" fill=\"#ffffff\"/>\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& entry = entries[i];
    const double x = bounds.min.x + u + static_cast<double>(i / legend_rows) * bounds.width() / 2;
    const double y = bounds.max.y + u * (0.5 + legend_line_spacing * static_cast<double>(i % legend_rows));
    const Box sample{{x, y}, {x + 1.6 * u, y + u}};
    const Point middle{x + 0.8 * u, y + 0.5 * u};
    switch (entry.sample) {
      case Sample::box:
        out << "<rect";
        write_box_attributes(sample, out);
        break;
      case Sample::line:
        out << "<path d=\"M" << drawing_number(sample.min.x) << ' ' << drawing_number(middle.y) << 'H'
            << drawing_number(sample.max.x) << '"';
        break;
      case Sample::cross:
        out << "<path d=\"M" << drawing_number(middle.x - 0.5 * u) << ' ' << drawing_number(middle.y) << 'h'
            << drawing_number(u) << 'M' << drawing_number(middle.x) << ' ' << drawing_number(sample.min.y) << 'v'
            << drawing_number(u) << '"';
        break;
      case Sample::ring:
        out << "<circle cx=\"" << drawing_number(middle.x) << "\" cy=\"" << drawing_number(middle.y) << "\" r=\""
            << drawing_number(0.45 * u) << '"';
        break;
    }
    out << ' ' << entry.style << "/>\n<text x=\"" << drawing_number(x + 2.2 * u) << "\" y=\""
        << drawing_number(y + 0.85 * u) << "\">" << escape_xml(entry.text) << "</text>\n";
  }
  out << "</g>\n";
}

}  // namespace

std::vector<Point> simplify_polyline(const std::vector<Point>& points, double tolerance) {
  if (points.size() <= 2) return points;
  std::vector<bool> kept(points.size(), false);
  kept.front() = kept.back() = true;
  // Spans still to split, by index; a stack instead of recursion, which a long trail could exhaust.
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, points.size() - 1}};
  const double tolerance_squared = tolerance * tolerance;
  while (!spans.empty()) {
    const auto [first, last] = spans.back();
    spans.pop_back();
    std::size_t farthest = first;
    double farthest_squared = tolerance_squared;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double d = squared_distance_to_segment(points[i], points[first], points[last]);
      if (d > farthest_squared) {
        farthest = i;
        farthest_squared = d;
      }
    }
    if (farthest == first) continue;
    kept[farthest] = true;
    spans.push_back({first, farthest});
    spans.push_back({farthest, last});
  }
  std::vector<Point> simplified;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (kept[i]) simplified.push_back(points[i]);
  }
  return simplified;
}

void write_svg(const RunPicture& picture, std::ostream& out) {
  write_header(picture, out);
  write_tree(picture.tree_edges, out);
  write_moving_trails(picture, out);
  write_walls(*picture.map, out);
  write_hidden_obstacles(picture, out);
  write_polyline("robot-path", simplify_polyline(picture.robot_path, drawing_tolerance),
                 "stroke=\"" + std::string(robot_colour) + "\" stroke-width=\"1.5\"", out);
  write_polyline("final-plan", picture.final_plan,
                 "stroke=\"" + std::string(plan_colour) + "\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"", out);
  write_moving_obstacles(picture, out);
  write_markers(picture, out);
  write_contacts(picture.contacts, out);
  write_legend(picture, out);
  out << "</svg>\n";
}

}  // namespace replan::experiments
