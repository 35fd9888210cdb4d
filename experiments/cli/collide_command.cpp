#include "experiments/cli/collide_command.h"

#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "geometry/base/parse_decimal.h"
#include "geometry/collision/map_collision_checker.h"
#include "geometry/maps/map_reader.h"

namespace replan::experiments {

namespace {

using geometry::CollisionChecker;
using geometry::Contact;

std::vector<double> parse_numbers(const std::string& line, const std::string& where) {
  std::vector<double> numbers;
  std::istringstream fields(line.substr(0, line.find('#')));
  std::string field;
  while (fields >> field) {
    const ParsedDecimal parsed = parse_finite_decimal(field);
    if (!parsed.value) throw std::runtime_error(where + ": " + parsed.problem);
    numbers.push_back(*parsed.value);
  }
  if (!numbers.empty() && numbers.size() != 2 && numbers.size() != 4) {
    throw std::runtime_error(where + ": expected 'x y' or 'x1 y1 x2 y2', got " + std::to_string(numbers.size()) +
                             " numbers");
  }
  return numbers;
}

void print_answer(const std::optional<Contact>& contact, std::ostream& output) {
  if (!contact) {
    output << "free\n";
  } else if (contact->obstacle == geometry::map_boundary_id) {
    output << "blocked boundary\n";
  } else {
    output << "blocked " << contact->obstacle << '\n';
  }
}

}  // namespace

std::size_t run_collide(const CollideOptions& options, std::istream& input, const std::string& input_name,
                        std::ostream& output) {
  const geometry::Map map = geometry::read_map(options.map, {options.robot_half_size, options.pbm_scale});
  const CollisionChecker checker = geometry::make_collision_checker(map, geometry::HiddenObstacles::included);
  std::string line;
  std::size_t blocked = 0;
  std::size_t line_number = 1;
  for (; std::getline(input, line); ++line_number) {
    const auto numbers = parse_numbers(line, input_name + ":" + std::to_string(line_number));
    if (numbers.empty()) continue;
    // A point is the zero-length segment at it: the same exact test answers both.
    const geometry::Point source{numbers[0], numbers[1]};
    const geometry::Point target = numbers.size() == 4 ? geometry::Point{numbers[2], numbers[3]} : source;
    const std::optional<Contact> contact = checker.first_contact({source, target});
    if (contact) ++blocked;
    print_answer(contact, output);
  }
  // getline stops both at the end and on a read error (a directory, an I/O error).
  if (input.bad() || !input.eof()) {
    throw std::runtime_error(input_name + ":" + std::to_string(line_number) + ": cannot be read");
  }
  return blocked;
}

}  // namespace replan::experiments
