// Files the tests read and folders they write: the source tree's data, whole-file reads,
// and fresh scratch folders that do not collide between concurrently running tests.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace replan::test_support {

inline std::filesystem::path source(const std::string& relative) {
  return std::filesystem::path(REPLAN_SOURCE_DIR) / relative;
}

inline std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Empty, under the system's temporary folder, named after the test and this process.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("replan-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace replan::test_support
