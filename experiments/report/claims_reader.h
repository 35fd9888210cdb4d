// The claims file (data/reference/claims.toml): one [[claim]] table per claim of the
// thesis; its format is in data/reference/README.md.
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/report/claim.h"

namespace replan::experiments {

// Throws FileError naming the file, the line of the entry or key at fault and the problem.
std::vector<Claim> read_claims(const std::filesystem::path& file);

}  // namespace replan::experiments
