// The moving-positions reader (experiments/scenario/moving_positions_reader.h): positions or
// a ScenarioError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "experiments/scenario/moving_positions_reader.h"
#include "experiments/scenario/scenario_error.h"
#include "tests/fuzz/fuzz_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in{std::string(replan::fuzz::as_text(data, size))};
  try {
    replan::experiments::parse_moving_positions(in, "fuzz.moving.txt");
  } catch (const replan::experiments::ScenarioError&) {
  }
  return 0;
}
