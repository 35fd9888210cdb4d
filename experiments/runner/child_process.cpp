#include "experiments/runner/child_process.h"

#include <dirent.h>
#include <fcntl.h>
#include <malloc.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <sysexits.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace replan::experiments {
namespace {

std::string system_problem(const std::string& what) { return what + ": " + std::strerror(errno); }

void lower_soft_limit(int resource, rlim_t value) {
  rlimit limit{};
  if (::getrlimit(resource, &limit) != 0) return;
  limit.rlim_cur = limit.rlim_max == RLIM_INFINITY ? value : std::min(value, limit.rlim_max);
  ::setrlimit(resource, &limit);
}

bool write_all(int descriptor, std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = ::write(descriptor, text.data(), text.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

// Keeps standard input, output and error and `output`, which becomes descriptor 3. The
// caller's other descriptors stay the caller's: a child holding runs.csv open would hold
// its lock after the caller was killed.
int keep_only_output(int output) {
  constexpr int kept = 3;
  if (output != kept && ::dup2(output, kept) < 0) ::_exit(EX_OSERR);
  if (::close_range(kept + 1, ~0U, 0) == 0) return kept;
  // Kernels before Linux 5.9 lack close_range.
  DIR* open_descriptors = ::opendir("/proc/self/fd");
  if (!open_descriptors) ::_exit(EX_OSERR);
  std::vector<int> to_close;
  while (const dirent* entry = ::readdir(open_descriptors)) {
    const int descriptor = std::atoi(entry->d_name);
    if (descriptor > kept && descriptor != ::dirfd(open_descriptors)) to_close.push_back(descriptor);
  }
  ::closedir(open_descriptors);
  for (const int descriptor : to_close) ::close(descriptor);
  return kept;
}

// _exit, not exit: the child must not flush the caller's buffered output a second time
// nor run its destructors (which would close what the caller still uses).
[[noreturn]] void be_child(const std::function<std::string()>& work, std::optional<std::size_t> address_space_bytes,
                           pid_t caller, int output) {
  // Orphaned, a runaway run would otherwise go on forever.
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != caller) ::_exit(EX_SOFTWARE);
  output = keep_only_output(output);
  lower_soft_limit(RLIMIT_CORE, 0);
  // Hands the caller's free heap pages back: reused, each would be copied on its first
  // write (copy-on-write), where a page handed back comes zeroed, more cheaply.
  ::malloc_trim(0);
  if (address_space_bytes && address_space_limit_supported()) {
    lower_soft_limit(RLIMIT_AS, static_cast<rlim_t>(*address_space_bytes));
  }
  std::string text;
  try {
    text = work();
  } catch (...) {
    ::_exit(EX_SOFTWARE);
  }
  ::_exit(write_all(output, text) ? 0 : EX_SOFTWARE);
}

ChildEnd end_of(int status, const rusage& usage) {
  if (WIFSIGNALED(status)) return {true, WTERMSIG(status), usage.ru_maxrss};
  return {false, WEXITSTATUS(status), usage.ru_maxrss};
}

}  // namespace

// GCC says ASan is on with __SANITIZE_ADDRESS__, clang with __has_feature.
bool address_space_limit_supported() {
#if defined(__SANITIZE_ADDRESS__)
  return false;
#elif defined(__has_feature)
  return !__has_feature(address_sanitizer);
#else
  return true;
#endif
}

std::string ChildEnd::describe() const {
  if (!by_signal) return "exited with status " + std::to_string(code);
  const char* abbreviation = ::sigabbrev_np(code);
  const char* description = ::strsignal(code);
  std::string text = abbreviation ? "SIG" + std::string(abbreviation) : "signal " + std::to_string(code);
  if (description) text += " (" + std::string(description) + ")";
  return text;
}

ChildProcess::ChildProcess(const std::function<std::string()>& work, std::optional<std::size_t> address_space_bytes) {
  int pipe_ends[2];
  if (::pipe2(pipe_ends, O_CLOEXEC) != 0) throw std::runtime_error(system_problem("cannot make a pipe"));
  const pid_t caller = ::getpid();
  pid_ = ::fork();
  if (pid_ == 0) be_child(work, address_space_bytes, caller, pipe_ends[1]);
  const int fork_errno = errno;
  // The caller keeps only the reading end, so that the output ends when the child does.
  ::close(pipe_ends[1]);
  output_ = pipe_ends[0];
  if (pid_ < 0) {
    ::close(output_);
    errno = fork_errno;
    throw std::runtime_error(system_problem("cannot start a child process"));
  }
  ::fcntl(output_, F_SETFL, ::fcntl(output_, F_GETFL) | O_NONBLOCK);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) kill();
  ::close(output_);
}

bool ChildProcess::read_output() {
  char buffer[4096];
  for (;;) {
    const ssize_t count = ::read(output_, buffer, sizeof buffer);
    if (count > 0) {
      text_.append(buffer, static_cast<std::size_t>(count));
    } else if (count == 0) {
      return false;
    } else if (errno == EAGAIN || errno == EWOULDBLOCK) {
      return true;
    } else if (errno != EINTR) {
      return false;  // the pipe broke: as good as ended
    }
  }
}

ChildEnd ChildProcess::wait() {
  if (pid_ <= 0) throw std::logic_error("the child process has already been reaped");
  int status = 0;
  rusage usage{};
  while (::wait4(pid_, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return end_of(status, usage);
}

ChildEnd ChildProcess::kill() {
  if (pid_ <= 0) throw std::logic_error("the child process has already been reaped");
  ::kill(pid_, SIGKILL);
  return wait();
}

}  // namespace replan::experiments
