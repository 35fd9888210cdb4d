#include "experiments/sim/tick_trace.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "geometry/base/number_text.h"
#include "geometry/base/parse_decimal.h"

namespace replan::experiments {
namespace {

constexpr const char* piece_prefix = "# piece,";

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

double number_at(const std::string& text, const std::string& where) {
  const ParsedDecimal parsed = parse_finite_decimal(text);
  if (!parsed.value) throw std::runtime_error(where + ": " + parsed.problem);
  return *parsed.value;
}

std::uint64_t tick_at(const std::string& text, const std::string& where) {
  const double value = number_at(text, where);
  if (value < 0 || value > 1e15 || value != static_cast<double>(static_cast<std::uint64_t>(value))) {
    throw std::runtime_error(where + ": the tick '" + text + "' is not a whole number >= 0");
  }
  return static_cast<std::uint64_t>(value);
}

}  // namespace

void write_trace_header(const World& world, std::ostream& out) {
  out << "# tick: 0 before the first; time: simulated seconds at the end of the tick; robot_x, robot_y: the "
         "robot's centre in map units (y down), a square of half-size "
      << number_text(world.map().robot_half_size)
      << "; moved: 1 if it moved in the tick; obs<id>_x, obs<id>_y: the centre of moving obstacle <id>, a square "
         "of half-size "
      << number_text(world.moving_half_size()) << ". Obstacle ids are one numbering: the map's "
      << world.map().obstacles.size() << " rectangles are 0.." << world.map().obstacles.size()
      << "-1, so moving ones start at " << world.map().obstacles.size()
      << ". Before a tick's row, lines '# piece,TICK,FRACTION,TIME,X,Y' give the robot's turn points in the tick: "
         "at (X, Y) at FRACTION of the tick (TIME seconds), driven straight from the point before, standing still "
         "after the last. Lines starting with # are comments (pandas: comment='#').\n";
  out << "tick,time,robot_x,robot_y,moved";
  for (std::size_t i = 0; i < world.moving_count(); ++i) {
    out << ",obs" << world.moving_id(i) << "_x,obs" << world.moving_id(i) << "_y";
  }
  out << '\n';
}

void write_trace_pieces(const RobotMotion& motion, std::uint64_t tick, double start_seconds, double tick_seconds,
                        std::ostream& out) {
  for (std::size_t i = 1; i < motion.points.size(); ++i) {
    out << piece_prefix << tick << ',' << number_text(motion.times[i]) << ','
        << number_text(start_seconds + motion.times[i] * tick_seconds) << ',' << number_text(motion.points[i].x) << ','
        << number_text(motion.points[i].y) << '\n';
  }
}

void write_trace_row(const World& world, std::uint64_t tick, bool moved, std::ostream& out) {
  out << tick << ',' << number_text(world.now()) << ',' << number_text(world.robot().x) << ','
      << number_text(world.robot().y) << ',' << (moved ? 1 : 0);
  for (std::size_t i = 0; i < world.moving_count(); ++i) {
    out << ',' << number_text(world.moving_centre(i).x) << ',' << number_text(world.moving_centre(i).y);
  }
  out << '\n';
}

std::vector<TracedTick> read_trace(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::vector<TracedTick> ticks;
  std::size_t columns = 0;  // of the header, once read
  TracedTick next;          // the tick being gathered: its turn points so far
  std::string line;
  for (std::size_t line_number = 1; std::getline(in, line); ++line_number) {
    const std::string where = file.string() + ":" + std::to_string(line_number);
    if (line.rfind(piece_prefix, 0) == 0) {
      const std::vector<std::string> fields = fields_of(line.substr(std::string(piece_prefix).size()));
      if (fields.size() != 5) throw std::runtime_error(where + ": a piece line needs TICK,FRACTION,TIME,X,Y");
      const std::uint64_t tick = tick_at(fields[0], where);
      const double fraction = number_at(fields[1], where);
      if (ticks.empty() || tick != ticks.back().tick + 1) {
        throw std::runtime_error(where + ": a piece of tick " + fields[0] + " does not come before that tick's row");
      }
      const double previous = next.robot.times.empty() ? 0 : next.robot.times.back();
      if (fraction < previous || fraction > 1) {
        throw std::runtime_error(where + ": the fraction " + fields[1] + " is not in [" + number_text(previous) +
                                 ", 1]");
      }
      next.robot.points.push_back({number_at(fields[3], where), number_at(fields[4], where)});
      next.robot.times.push_back(fraction);
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = fields_of(line);
    if (columns == 0) {
      if (fields.size() < 5 || fields[0] != "tick" || fields.size() % 2 == 0) {
        throw std::runtime_error(where + ": expected the header 'tick,time,robot_x,robot_y,moved,...'");
      }
      columns = fields.size();
      continue;
    }
    if (fields.size() != columns) {
      throw std::runtime_error(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(columns));
    }
    const std::uint64_t tick = tick_at(fields[0], where);
    if (tick != (ticks.empty() ? 0 : ticks.back().tick + 1)) {
      throw std::runtime_error(where + ": tick " + fields[0] + " out of order");
    }
    const geometry::Point end{number_at(fields[2], where), number_at(fields[3], where)};
    TracedTick traced = std::move(next);
    next = {};
    traced.tick = tick;
    const geometry::Point start = ticks.empty() ? end : ticks.back().robot.end();
    traced.robot.points.insert(traced.robot.points.begin(), start);
    traced.robot.times.insert(traced.robot.times.begin(), 0);
    if (traced.robot.end() != end) {
      throw std::runtime_error(where + ": the tick's turn points end at (" + number_text(traced.robot.end().x) + ", " +
                               number_text(traced.robot.end().y) + "), its row puts the robot at (" + fields[2] + ", " +
                               fields[3] + ")");
    }
    for (std::size_t i = 5; i + 1 < fields.size(); i += 2) {
      traced.moving_centres.push_back({number_at(fields[i], where), number_at(fields[i + 1], where)});
    }
    ticks.push_back(std::move(traced));
  }
  if (in.bad() || !in.eof()) throw std::runtime_error(file.string() + ": cannot be read");
  if (ticks.empty()) throw std::runtime_error(file.string() + ": holds no tick 0");
  if (!next.robot.points.empty())
    throw std::runtime_error(file.string() + ": ends with pieces of a tick without its row");
  return ticks;
}

}  // namespace replan::experiments
