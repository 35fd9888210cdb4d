// The exception of every reader of user files (maps, scenarios, experiments, paths), so a
// caller reports any bad file the same way: what() reads "FILE:LINE: problem" like a
// compiler's diagnostic.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace replan {

class FileError : public std::runtime_error {
 public:
  // line is 1-based; 0 when the problem belongs to no single line (the file can't be
  // opened, binary data), and what() then reads "FILE: problem".
  FileError(std::string file, std::size_t line, std::string problem);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string problem_;
};

}  // namespace replan
