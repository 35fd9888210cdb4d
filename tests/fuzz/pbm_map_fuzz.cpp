// The PBM reader (geometry/maps/pbm_map_reader.h), P1 and P4: a map or a MapError. The scale
// stays 1: the reader takes it from the command line, not from the file.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "geometry/maps/map_error.h"
#include "geometry/maps/pbm_map_reader.h"
#include "tests/fuzz/fuzz_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in{std::string(replan::fuzz::as_text(data, size))};
  try {
    replan::geometry::parse_pbm_map(in, "fuzz.pbm");
  } catch (const replan::geometry::MapError&) {
  }
  return 0;
}
