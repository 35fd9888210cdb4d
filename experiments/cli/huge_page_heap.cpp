#include "experiments/cli/huge_page_heap.h"

#include <unistd.h>

#include <cstdlib>
#include <string_view>

namespace replan::experiments {

namespace {
constexpr std::string_view hugetlb_tunable = "glibc.malloc.hugetlb";
}  // namespace

std::optional<std::string> tunables_with_huge_page_heap(const char* current) {
  const std::string_view tunables = current == nullptr ? std::string_view() : current;
  // Tunables are name=value pairs separated by colons.
  for (std::size_t begin = 0; begin <= tunables.size();) {
    const std::size_t end = std::min(tunables.find(':', begin), tunables.size());
    const std::string_view pair = tunables.substr(begin, end - begin);
    if (pair.substr(0, pair.find('=')) == hugetlb_tunable) return std::nullopt;
    begin = end + 1;
  }
  std::string amended(tunables);
  if (!amended.empty()) amended += ':';
  amended += hugetlb_tunable;
  amended += "=1";
  return amended;
}

void restart_with_huge_page_heap(char** argv) {
#ifdef __GLIBC__
  const std::optional<std::string> tunables = tunables_with_huge_page_heap(std::getenv("GLIBC_TUNABLES"));
  if (!tunables || setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
#else
  (void)argv;
#endif
}

}  // namespace replan::experiments
