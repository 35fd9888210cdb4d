// FNV-1a, 64 bits: the one hash replan computes itself. std::hash differs between standard
// libraries, and random streams keyed by names, like the fingerprints that tell an edited
// input apart in a manifest, must not. Not a cryptographic hash: it tells edits apart, it
// does not resist forgery.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace replan {

class Fnv1a {
 public:
  void add(std::string_view bytes);
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;  // the specification's offset basis
};

std::uint64_t fnv1a(std::string_view bytes);

// "fnv1a64:" and 16 hexadecimal digits of the hash of the file's bytes; nullopt for a file
// that cannot be read.
std::optional<std::string> file_fingerprint(const std::filesystem::path& file);

}  // namespace replan
