#include "experiments/cli/data_paths.h"

#include <cstdlib>
#include <system_error>

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

// An installed tree holds the thesis's numbers; any other folder is not one.
bool holds_data(const fs::path& root) {
  std::error_code ignored;
  return fs::is_directory(DataPaths{root}.reference(), ignored);
}

}  // namespace

DataPaths data_paths(const fs::path& environment, const fs::path& program, const fs::path& source_tree) {
  // Taken as given: a wrong folder is then reported, by name, by the command that reads it.
  if (!environment.empty()) return {environment};
  if (!program.empty()) {
    const fs::path installed = program.parent_path().parent_path() / "share" / "replan";
    if (holds_data(installed)) return {installed};
  }
  return {source_tree};
}

DataPaths data_paths() {
  const char* environment = std::getenv("REPLAN_DATA_DIR");
  std::error_code unreadable;  // then no installed tree is looked for
  const fs::path program = fs::read_symlink("/proc/self/exe", unreadable);
  return data_paths(environment ? environment : "", program, REPLAN_SOURCE_TREE);
}

}  // namespace replan::experiments
