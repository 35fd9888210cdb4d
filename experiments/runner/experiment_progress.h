// The progress line of an experiment on standard error: runs done of the total, failures,
// time elapsed and an estimate of the time left. On a terminal it is rewritten in place a
// few times a second; in a log file (a batch job's) it is a new line now and then.
#pragma once

#include <chrono>
#include <cstddef>
#include <ostream>

namespace replan::experiments {

class ProgressLine {
 public:
  enum class Style { in_place, log_lines };
  // `total` runs, of which `already_done` were done before this invocation.
  ProgressLine(std::ostream& out, std::size_t total, std::size_t already_done, Style style);

  // Shows the counts of this invocation if the last update is old enough.
  void update(std::size_t done, std::size_t failures);
  // Shows the final counts and ends the line.
  void finish(std::size_t done, std::size_t failures);

 private:
  void show(std::size_t done, std::size_t failures);

  std::ostream& out_;
  std::size_t total_;
  std::size_t already_done_;
  Style style_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_shown_;
  std::size_t last_width_ = 0;
};

}  // namespace replan::experiments
