#include "experiments/runner/child_process.h"

#include <signal.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

using replan::experiments::ChildProcess;

namespace {

// Reads until the child's output ends.
std::string all_output(ChildProcess& child) {
  while (child.read_output()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return child.output();
}

}  // namespace

TEST_CASE("a child process sends back the text of its work and exits with status 0", "[runner]") {
  ChildProcess child([] { return std::string(100000, 'x') + "\n"; }, std::nullopt);
  // More than a pipe holds at once: the child waits for the reader.
  CHECK(all_output(child) == std::string(100000, 'x') + "\n");
  const auto end = child.wait();
  CHECK_FALSE(end.by_signal);
  CHECK(end.code == 0);
  CHECK(end.describe() == "exited with status 0");
}

TEST_CASE("a child whose work throws exits with status 70 and sends nothing", "[runner]") {
  ChildProcess child([]() -> std::string { throw std::runtime_error("no"); }, std::nullopt);
  CHECK(all_output(child).empty());
  CHECK(child.wait().describe() == "exited with status 70");
}

TEST_CASE("a child killed is described by its signal", "[runner]") {
  ChildProcess child(
      []() -> std::string {
        for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      },
      std::nullopt);
  const auto end = child.kill();
  CHECK(end.by_signal);
  CHECK(end.code == SIGKILL);
  CHECK(end.describe() == "SIGKILL (Killed)");
}

// The child's peak memory is its own: 256 MiB it touched count in full, whatever the
// caller holds; a child that allocates nothing stays well below that.
TEST_CASE("a child's peak resident memory is measured", "[runner]") {
  constexpr std::size_t touched = std::size_t{256} << 20;
  ChildProcess idle([] { return std::string("done\n"); }, std::nullopt);
  all_output(idle);
  const long idle_kib = idle.wait().peak_rss_kib;
  ChildProcess hungry(
      [] {
        const std::unique_ptr<char[]> block(new char[touched]);
        // Volatile, so that the compiler cannot leave out the writes and the allocation.
        volatile char* bytes = block.get();
        for (std::size_t page = 0; page < touched; page += 4096) bytes[page] = 1;
        return std::string(1, bytes[touched - 4096] == 1 ? 'y' : 'n');
      },
      std::nullopt);
  CHECK(all_output(hungry) == "y");
  const long hungry_kib = hungry.wait().peak_rss_kib;
  CHECK(idle_kib > 0);
  CHECK(hungry_kib >= static_cast<long>(touched >> 10));
  CHECK(idle_kib < hungry_kib - static_cast<long>(touched >> 11));
}
