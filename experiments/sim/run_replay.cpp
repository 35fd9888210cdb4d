#include "experiments/sim/run_replay.h"

#include <cstdio>

#include "experiments/sim/drawing_number.h"
#include "geometry/base/number_text.h"

namespace replan::experiments {
namespace {

// Safe inside the page's <script> element too: '<' is escaped, so no "</script>" appears.
std::string json_text(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (c == '<' || static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      quoted += escaped;
    } else {
      quoted += c;
    }
  }
  return quoted + '"';
}

void write_point(geometry::Point p, std::ostream& out) { out << drawing_number(p.x) << ',' << drawing_number(p.y); }

void write_box(const geometry::Box& box, std::ostream& out) {
  write_point(box.min, out);
  out << ',';
  write_point(box.max, out);
}

// Points flattened, x then y: [x0,y0,x1,y1,...].
void write_points(const std::vector<geometry::Point>& points, std::ostream& out) {
  out << '[';
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) out << ',';
    write_point(points[i], out);
  }
  out << ']';
}

template <typename Value, typename Write>
void write_array(const std::vector<Value>& values, Write write, std::ostream& out) {
  out << '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out << ',';
    write(values[i]);
  }
  out << ']';
}

}  // namespace

void RunReplay::start(const World& world, double tick_seconds, std::string title) {
  title_ = std::move(title);
  map_ = world.map();
  tick_seconds_ = tick_seconds;
  moving_half_size_ = world.moving_half_size();
  first_moving_id_ =
      world.moving_count() > 0 ? world.moving_id(0) : static_cast<geometry::ObstacleId>(map_.obstacles.size());
  revealed_at_.assign(map_.obstacles.size(), -1);
}

void RunReplay::record_tick(const World& world, const planners::Planner& planner, std::uint64_t lookups) {
  const std::uint64_t tick = world.ticks();
  const std::vector<bool>& revealed = world.revealed();
  for (std::size_t id = 0; id < revealed_at_.size() && id < revealed.size(); ++id) {
    if (revealed[id] && revealed_at_[id] < 0) revealed_at_[id] = static_cast<std::int64_t>(tick);
  }
  robot_.push_back(world.robot());
  std::vector<geometry::Point> moving(world.moving_count());
  for (std::size_t i = 0; i < moving.size(); ++i) moving[i] = world.moving_centre(i);
  moving_.push_back(std::move(moving));
  plans_.push_back(planner.path().waypoints());
  collision_checks_.push_back(world.known().collision_checks());
  lookups_.push_back(lookups);
  for (std::size_t i = contacts_.size(); i < world.contacts().size(); ++i) {
    contacts_.push_back({tick, world.contacts()[i]});
  }
  if (tick % replay_tree_every_ticks == 0) record_tree(world, planner);
}

void RunReplay::finish(const World& world, const planners::Planner& planner) {
  if (world.ticks() % replay_tree_every_ticks != 0) record_tree(world, planner);
}

void RunReplay::record_tree(const World& world, const planners::Planner& planner) {
  TreeSnapshot snapshot{world.ticks(), {}};
  planner.append_tree_edges(snapshot.edges);
  // A snapshot the same as the last one adds nothing; nor does an empty first one (a
  // planner without a tree).
  const bool unchanged = trees_.empty() ? snapshot.edges.empty() : snapshot.edges == trees_.back().edges;
  if (!unchanged) trees_.push_back(std::move(snapshot));
}

void RunReplay::write_json(std::ostream& out) const {
  out << "{\"title\":" << json_text(title_) << ",\"tick_seconds\":" << drawing_number(tick_seconds_)
      << ",\"tree_every_ticks\":" << replay_tree_every_ticks << ",\"bounds\":[";
  write_box(map_.bounds, out);
  out << "],\"robot_half_size\":" << drawing_number(map_.robot_half_size)
      << ",\"moving_half_size\":" << drawing_number(moving_half_size_) << ",\"first_moving_id\":" << first_moving_id_
      << ",\"start\":[";
  write_point(map_.start.value_or(robot_.empty() ? geometry::Point{} : robot_.front()), out);
  out << "],\"goal\":[";
  write_point(map_.goal.value_or(geometry::Point{}), out);
  // Each obstacle [x0,y0,x1,y1,revealed]: revealed is -1 for a static one (always known),
  // else the tick a hidden one was sensed, or null if never.
  out << "],\"obstacles\":";
  write_array(
      map_.obstacles,
      [&](const geometry::Obstacle& obstacle) {
        out << '[';
        write_box(obstacle.box, out);
        if (obstacle.kind != geometry::ObstacleKind::hidden) {
          out << ",-1]";
        } else if (revealed_at_[obstacle.id] < 0) {
          out << ",null]";
        } else {
          out << ',' << revealed_at_[obstacle.id] << ']';
        }
      },
      out);
  out << ",\n\"robot\":";
  write_points(robot_, out);
  out << ",\n\"moving\":";
  write_array(
      moving_, [&](const std::vector<geometry::Point>& points) { write_points(points, out); }, out);
  out << ",\n\"plans\":";
  write_array(
      plans_, [&](const std::vector<geometry::Point>& points) { write_points(points, out); }, out);
  out << ",\n\"collision_checks\":";
  write_array(
      collision_checks_, [&](std::uint64_t value) { out << value; }, out);
  out << ",\n\"lookups\":";
  write_array(
      lookups_, [&](std::uint64_t value) { out << value; }, out);
  // Each contact [tick, time, x, y, obstacle id]: the tick during which it began.
  out << ",\n\"contacts\":";
  write_array(
      contacts_,
      [&](const Contact& contact) {
        out << '[' << contact.tick << ',' << number_text(contact.event.time) << ',';
        write_point(contact.event.robot, out);
        out << ',' << contact.event.obstacle << ']';
      },
      out);
  // Each snapshot {tick, edges: [x0,y0,x1,y1,...]}.
  out << ",\n\"trees\":";
  write_array(
      trees_,
      [&](const TreeSnapshot& snapshot) {
        out << "{\"tick\":" << snapshot.tick << ",\"edges\":[";
        for (std::size_t i = 0; i < snapshot.edges.size(); ++i) {
          if (i > 0) out << ',';
          write_point(snapshot.edges[i].source, out);
          out << ',';
          write_point(snapshot.edges[i].target, out);
        }
        out << "]}";
      },
      out);
  out << "}\n";
}

}  // namespace replan::experiments
