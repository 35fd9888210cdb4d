#include "geometry/base/file_error.h"

#include <utility>

namespace replan {

namespace {

std::string diagnostic(const std::string& file, std::size_t line, const std::string& problem) {
  if (line == 0) return file + ": " + problem;
  return file + ":" + std::to_string(line) + ": " + problem;
}

}  // namespace

FileError::FileError(std::string file, std::size_t line, std::string problem)
    : std::runtime_error(diagnostic(file, line, problem)),
      file_(std::move(file)),
      line_(line),
      problem_(std::move(problem)) {}

}  // namespace replan
