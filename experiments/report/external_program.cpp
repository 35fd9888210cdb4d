#include "experiments/report/external_program.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>

extern char** environ;

namespace replan::experiments {
namespace {

namespace fs = std::filesystem;

std::string command_text(const std::vector<std::string>& arguments) {
  std::string text;
  for (const std::string& argument : arguments) text += (text.empty() ? "" : " ") + argument;
  return text;
}

// posix_spawn's file actions, released on every path out.
class SpawnActions {
 public:
  SpawnActions() { posix_spawn_file_actions_init(&actions_); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions_); }
  SpawnActions(const SpawnActions&) = delete;
  SpawnActions& operator=(const SpawnActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

}  // namespace

std::optional<fs::path> find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view folders(path);
  while (true) {
    const std::size_t end = folders.find(':');
    const std::string_view folder = folders.substr(0, end);
    const fs::path candidate = fs::path(folder.empty() ? "." : std::string(folder)) / name;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
    if (end == std::string_view::npos) return std::nullopt;
    folders.remove_prefix(end + 1);
  }
}

void require_program(const std::string& name, const std::string& debian_package) {
  if (find_program(name)) return;
  throw std::runtime_error(name + " is not on PATH: install the Debian package " + debian_package +
                           " (scripts/install-deps.sh installs it)");
}

void run_program(const std::vector<std::string>& arguments, const fs::path& folder, const fs::path& log) {
  const std::optional<fs::path> found = find_program(arguments.at(0));
  if (!found) throw std::runtime_error(arguments[0] + " is not on PATH");
  // Absolute: the child changes folder before it starts the program.
  const fs::path program = fs::absolute(*found);
  const fs::path log_path = fs::absolute(log);
  SpawnActions actions;
  // The child's working folder and its output; posix_spawn_file_actions_addchdir_np is
  // glibc's (2.29 and later).
  if (posix_spawn_file_actions_addchdir_np(actions.get(), folder.c_str()) != 0 ||
      posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                       0644) != 0 ||
      posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO) != 0 ||
      posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0) != 0) {
    throw std::runtime_error("cannot prepare to run " + arguments[0]);
  }
  std::vector<char*> argv;
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  pid_t child = 0;
  if (const int error = posix_spawn(&child, program.c_str(), actions.get(), nullptr, argv.data(), environ);
      error != 0) {
    throw std::runtime_error("cannot run " + program.string() + ": " + std::strerror(error));
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("lost " + arguments[0] + ": " + std::strerror(errno));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  const std::string how = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                            : "was killed by signal " + std::to_string(WTERMSIG(status));
  throw std::runtime_error(command_text(arguments) + " (in " + folder.string() + ") " + how + "; its output is in " +
                           log_path.string());
}

}  // namespace replan::experiments
