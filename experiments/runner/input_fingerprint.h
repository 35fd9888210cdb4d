// What an input file held, in a few characters: the manifest records it beside the file's
// name, so that a resume after the file was edited is refused like one after a changed key.
#pragma once

#include <filesystem>
#include <string>

namespace replan::experiments {

// "fnv1a64:" and 16 hex digits of FNV-1a over the file's bytes (not a cryptographic hash:
// it tells edits apart, it does not resist forgery); "unreadable" for a file that cannot
// be read, whose runs report it.
std::string input_fingerprint(const std::filesystem::path& file);

}  // namespace replan::experiments
