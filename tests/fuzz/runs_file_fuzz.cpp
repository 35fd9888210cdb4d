// The resume reader of runs.csv (experiments/runner/experiment_runs_file.h: read_runs_file):
// rows, or a std::runtime_error naming the file and line.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "experiments/runner/experiment_runs_file.h"
#include "tests/fuzz/fuzz_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  try {
    experiments::read_runs_file(fuzz::write_fuzz_file("runs.csv", fuzz::as_text(data, size)));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
