// A scratch folder of this process's own, removed when the tests end: CTest runs test
// cases in parallel processes, so each needs a folder no other one writes.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace replan::test_support {

class ScratchFolder {
 public:
  // Under the system's temporary folder, named after the test file and this process.
  explicit ScratchFolder(const std::string& name)
      : root_(std::filesystem::temp_directory_path() / ("replan-" + name + "-" + std::to_string(::getpid()))) {}
  ~ScratchFolder() {
    std::error_code ignored;  // a destructor at exit must not throw
    std::filesystem::remove_all(root_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& root() const { return root_; }

  // root()/name, emptied of what an earlier test left there; not created.
  std::filesystem::path fresh(const std::string& name) const {
    const std::filesystem::path folder = root_ / name;
    std::filesystem::remove_all(folder);
    return folder;
  }

 private:
  std::filesystem::path root_;
};

}  // namespace replan::test_support
