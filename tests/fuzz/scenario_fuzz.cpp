// The scenario reader (experiments/scenario/scenario_reader.h): scenarios or a ScenarioError.
// The input may name map.rmap and positions.txt beside it (fuzz_fixtures.h).
#include <cstddef>
#include <cstdint>
#include <string>

#include "experiments/scenario/scenario_error.h"
#include "experiments/scenario/scenario_reader.h"
#include "tests/fuzz/fuzz_files.h"
#include "tests/fuzz/fuzz_fixtures.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  static const bool fixtures_written = [] {
    fuzz::write_fuzz_file(std::string(fuzz::map_name), fuzz::map_text);
    fuzz::write_fuzz_file(std::string(fuzz::positions_name), fuzz::positions_text);
    return true;
  }();
  (void)fixtures_written;
  try {
    experiments::read_scenarios(fuzz::write_fuzz_file(std::string(fuzz::scenario_name), fuzz::as_text(data, size)));
  } catch (const experiments::ScenarioError&) {
  }
  return 0;
}
