// The text map reader (geometry/maps/text_map_reader.h): every input is a map or a MapError,
// and a map it reads is given back exactly by write_text_map(), as that function promises.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "geometry/maps/map_error.h"
#include "geometry/maps/text_map_reader.h"
#include "tests/fuzz/fuzz_files.h"

namespace {

bool same_map(const replan::geometry::Map& a, const replan::geometry::Map& b) {
  return a.bounds == b.bounds && a.obstacles == b.obstacles && a.start == b.start && a.goal == b.goal &&
         a.robot_half_size == b.robot_half_size;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan::geometry;
  std::istringstream in{std::string(replan::fuzz::as_text(data, size))};
  Map map;
  try {
    map = parse_text_map(in, "fuzz.rmap");
  } catch (const MapError&) {
    return 0;
  }
  std::ostringstream written;
  write_text_map(map, written);
  std::istringstream written_in(written.str());
  if (!same_map(parse_text_map(written_in, "written.rmap"), map)) std::abort();
  return 0;
}
