#include "experiments/runner/experiment_progress.h"

#include <cstdio>
#include <string>

namespace replan::experiments {
namespace {

using Clock = std::chrono::steady_clock;

// A terminal line a few times a second; a log line twice a minute.
Clock::duration update_interval(ProgressLine::Style style) {
  return style == ProgressLine::Style::in_place ? std::chrono::milliseconds(250) : std::chrono::seconds(30);
}

std::string clock_text(double seconds) {
  const auto total = static_cast<long long>(seconds + 0.5);
  char text[32];
  if (total >= 3600) {
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", total / 3600, total / 60 % 60, total % 60);
  } else {
    std::snprintf(text, sizeof text, "%lld:%02lld", total / 60, total % 60);
  }
  return text;
}

}  // namespace

ProgressLine::ProgressLine(std::ostream& out, std::size_t total, std::size_t already_done, Style style)
    : out_(out), total_(total), already_done_(already_done), style_(style), start_(Clock::now()), last_shown_(start_) {}

void ProgressLine::update(std::size_t done, std::size_t failures) {
  if (Clock::now() - last_shown_ < update_interval(style_)) return;
  show(done, failures);
}

void ProgressLine::finish(std::size_t done, std::size_t failures) {
  show(done, failures);
  if (style_ == Style::in_place) out_ << '\n';
  out_.flush();
}

void ProgressLine::show(std::size_t done, std::size_t failures) {
  last_shown_ = Clock::now();
  const double elapsed = std::chrono::duration<double>(last_shown_ - start_).count();
  std::string line = "replan: " + std::to_string(already_done_ + done) + "/" + std::to_string(total_) + " runs, " +
                     std::to_string(failures) + " failed, " + clock_text(elapsed) + " elapsed";
  const std::size_t left = total_ - already_done_ - done;
  if (left == 0) {
    line += ", done";
  } else if (done > 0) {
    line += ", about " + clock_text(elapsed / static_cast<double>(done) * static_cast<double>(left)) + " left";
  }
  if (style_ == Style::in_place) {
    // Blanks cover what is left of a longer previous line.
    const std::size_t width = line.size();
    if (width < last_width_) line.append(last_width_ - width, ' ');
    last_width_ = width;
    out_ << '\r' << line;
  } else {
    out_ << line << '\n';
  }
  out_.flush();
}

}  // namespace replan::experiments
