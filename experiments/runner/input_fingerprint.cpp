#include "experiments/runner/input_fingerprint.h"

#include <array>
#include <cstdint>
#include <fstream>

namespace replan::experiments {

std::string input_fingerprint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "unreadable";
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  std::array<char, 1 << 16> chunk{};
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      hash = (hash ^ static_cast<unsigned char>(chunk[static_cast<std::size_t>(i)])) * 0x100000001b3ULL;
    }
  }
  if (in.bad()) return "unreadable";
  constexpr char digits[] = "0123456789abcdef";
  std::string text = "fnv1a64:";
  for (int shift = 60; shift >= 0; shift -= 4) text += digits[(hash >> shift) & 0xf];
  return text;
}

}  // namespace replan::experiments
