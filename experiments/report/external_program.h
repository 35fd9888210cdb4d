// The programs replan hands work to (gnuplot draws the figures, pdflatex sets the paper):
// found on PATH and run with an argument vector, never through a shell, so folder names
// need no quoting.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace replan::experiments {

// The program's path if an executable of that name is on PATH.
std::optional<std::filesystem::path> find_program(const std::string& name);

// Throws std::runtime_error naming the program and the Debian package that provides it
// when it is not on PATH.
void require_program(const std::string& name, const std::string& debian_package);

// Runs `arguments` (the program first, looked up on PATH) in `folder`, its standard output
// and error going to `log`, and waits for it. Throws std::runtime_error if it cannot be
// started or does not exit with status 0, naming the log.
void run_program(const std::vector<std::string>& arguments, const std::filesystem::path& folder,
                 const std::filesystem::path& log);

}  // namespace replan::experiments
