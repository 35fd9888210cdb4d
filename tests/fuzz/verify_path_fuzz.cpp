// `replan verify`'s path files (experiments/cli/verify_command.h: read_path_file), checked
// against a fixed map: a report, or a std::runtime_error naming the file and line.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "experiments/cli/verify_command.h"
#include "tests/fuzz/fuzz_files.h"
#include "tests/fuzz/fuzz_fixtures.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  static const std::filesystem::path map = fuzz::write_fuzz_file(std::string(fuzz::map_name), fuzz::map_text);
  const experiments::VerifyOptions options{map, fuzz::write_fuzz_file("fuzz.path", fuzz::as_text(data, size)),
                                           std::nullopt, 1};
  std::ostringstream report;
  try {
    experiments::run_verify(options, report);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
