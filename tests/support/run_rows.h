// An experiment's runs.csv rows as tests compare them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace replan::test_support {

// The rows in file order, with the one column no two runs share (CPU seconds) blanked.
std::vector<std::vector<std::string>> rows_without_cpu_seconds(const std::filesystem::path& folder);

}  // namespace replan::test_support
