// `replan collide`'s queries (experiments/cli/collide_command.h) against a fixed map: every
// line answered, or a std::runtime_error naming the line.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "experiments/cli/collide_command.h"
#include "tests/fuzz/fuzz_files.h"
#include "tests/fuzz/fuzz_fixtures.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  static const experiments::CollideOptions options{fuzz::write_fuzz_file(std::string(fuzz::map_name), fuzz::map_text),
                                                   std::nullopt, 1};
  std::istringstream queries{std::string(fuzz::as_text(data, size))};
  std::ostringstream answers;
  try {
    experiments::run_collide(options, queries, "fuzz-queries", answers);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
