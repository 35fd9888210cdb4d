// What the fuzz targets share: the input as text, and a file holding it for the readers that
// take a path. Each process has its own folder (libFuzzer's -fork and -jobs run several), made
// on first use, whose files every iteration rewrites, removed when the process exits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace replan::fuzz {

std::string_view as_text(const std::uint8_t* data, std::size_t size);

// The process's folder: files written there are what a fuzzed file may name beside itself.
const std::filesystem::path& fuzz_folder();

// Writes `contents` to `name` in fuzz_folder(), replacing what was there, and returns its path.
std::filesystem::path write_fuzz_file(const std::string& name, std::string_view contents);

}  // namespace replan::fuzz
