// A piece of work done in a child process of its own, its result sent back as text
// through a pipe: a crash, a runaway loop or a memory blow-up in it ends the child, never
// the caller. The child is a fork() of the caller and starts with everything the caller
// holds in memory, so nothing is sent to it; fork only from a single-threaded process.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace replan::experiments {

// False under AddressSanitizer, whose shadow memory takes terabytes of address space at
// start: a limit on a child's address space is then not applied.
bool address_space_limit_supported();

// How a child ended.
struct ChildEnd {
  bool by_signal = false;
  int code = 0;  // the exit status, or the signal
  // The child's peak resident set size (wait4's ru_maxrss, KiB on Linux).
  long peak_rss_kib = 0;
  // "exited with status 1", "SIGSEGV (Segmentation fault)".
  std::string describe() const;
};

class ChildProcess {
 public:
  // Forks a child that does `work` with its address space limited to `address_space_bytes`
  // (none if nullopt or unsupported), no core dump and none of the caller's descriptors
  // but standard input, output and error, writes the text `work` returns and exits with
  // status 0. A child whose work throws exits with status EX_SOFTWARE (70); a child whose
  // caller dies is killed. Throws std::runtime_error if it cannot fork.
  ChildProcess(const std::function<std::string()>& work, std::optional<std::size_t> address_space_bytes);
  // Kills and reaps a child that was neither waited for nor killed.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The end of the pipe to poll for the child's output; it never blocks.
  int output_descriptor() const { return output_; }
  // Reads what the child has written since the last call; false once its output ended.
  bool read_output();
  const std::string& output() const { return text_; }

  // Waits for the child to end; call once its output ended.
  ChildEnd wait();
  // Kills the child (SIGKILL) and waits for it.
  ChildEnd kill();

 private:
  pid_t pid_ = -1;  // -1 once reaped
  int output_ = -1;
  std::string text_;
};

}  // namespace replan::experiments
