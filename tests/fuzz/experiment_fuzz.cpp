// The experiment file reader (experiments/runner/experiment_file.h): an experiment or a
// ScenarioError. The input may name scenario.toml beside it, which names map.rmap and
// positions.txt (fuzz_fixtures.h).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "experiments/runner/experiment_file.h"
#include "experiments/scenario/scenario_error.h"
#include "tests/fuzz/fuzz_files.h"
#include "tests/fuzz/fuzz_fixtures.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  static const bool fixtures_written = [] {
    fuzz::write_fuzz_file(std::string(fuzz::map_name), fuzz::map_text);
    fuzz::write_fuzz_file(std::string(fuzz::positions_name), fuzz::positions_text);
    fuzz::write_fuzz_file(std::string(fuzz::scenario_name), fuzz::scenario_text);
    return true;
  }();
  (void)fixtures_written;
  const std::string_view text = fuzz::as_text(data, size);
  // Plugins are loaded, not read: dlopen would run whatever library the input names.
  if (text.find("plugins") != std::string_view::npos) return 0;
  try {
    experiments::read_experiment_file(fuzz::write_fuzz_file("experiment.toml", text));
  } catch (const experiments::ScenarioError&) {
  }
  return 0;
}
