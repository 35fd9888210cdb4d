// The MovingAI .map reader (geometry/maps/movingai_map_reader.h): a map or a MapError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "geometry/maps/map_error.h"
#include "geometry/maps/movingai_map_reader.h"
#include "tests/fuzz/fuzz_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in{std::string(replan::fuzz::as_text(data, size))};
  try {
    replan::geometry::parse_movingai_map(in, "fuzz.map");
  } catch (const replan::geometry::MapError&) {
  }
  return 0;
}
