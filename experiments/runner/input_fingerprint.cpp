#include "experiments/runner/input_fingerprint.h"

#include "geometry/base/fnv1a.h"

namespace replan::experiments {

std::string input_fingerprint(const std::filesystem::path& file) {
  return file_fingerprint(file).value_or("unreadable");
}

}  // namespace replan::experiments
