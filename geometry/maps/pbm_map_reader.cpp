#include "geometry/maps/pbm_map_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <iterator>
#include <string_view>

#include "geometry/base/number_text.h"
#include "geometry/maps/grid_to_boxes.h"
#include "geometry/maps/map_error.h"

namespace replan::geometry {

namespace {

// Guards against a corrupt header asking for an absurd allocation.
constexpr std::size_t max_pixels = std::size_t{1} << 30;

bool is_pbm_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// A cursor over the whole image that keeps the line number for the text parts.
class PbmParser {
 public:
  PbmParser(std::string data, const std::string& source) : data_(std::move(data)), source_(source) {}

  Map parse(const PbmReadOptions& options) {
    check_options(options);
    const std::string_view magic = std::string_view(data_).substr(0, 2);
    if (magic != "P1" && magic != "P4") {
      fail(1, "bad magic number '" + printable(magic) + "': not a PBM image (expected P1 or P4)");
    }
    position_ = 2;
    const std::size_t width = read_dimension("width");
    const std::size_t height = read_dimension("height");
    if (width > max_pixels / height) {
      fail(line_, "bad dimensions: " + std::to_string(width) + " x " + std::to_string(height) +
                      " pixels is more than " + std::to_string(max_pixels));
    }
    OccupancyGrid grid(width, height);
    if (magic == "P1") {
      read_plain_pixels(grid);
    } else {
      read_raw_pixels(grid);
    }
    Map map;
    map.bounds = {{0, 0}, {static_cast<double>(width) * options.scale, static_cast<double>(height) * options.scale}};
    if (!std::isfinite(map.bounds.max.x) || !std::isfinite(map.bounds.max.y)) {
      fail(0, std::to_string(width) + " x " + std::to_string(height) + " pixels at scale " +
                  number_text(options.scale) + " give a map without finite bounds");
    }
    for (const Box& box : grid_to_boxes(grid, options.scale)) {
      map.obstacles.push_back({static_cast<ObstacleId>(map.obstacles.size()), box, ObstacleKind::static_obstacle});
    }
    map.robot_half_size = options.robot_half_size;
    map.source = source_;
    return map;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& problem) const { throw MapError(source_, line, problem); }

  static std::string printable(std::string_view text) {
    std::string shown;
    for (const char c : text) shown += (c >= ' ' && c <= '~') ? std::string(1, c) : "\\x" + hex_byte(c);
    return shown;
  }

  static std::string hex_byte(char c) {
    constexpr std::string_view digits = "0123456789abcdef";
    const auto byte = static_cast<unsigned char>(c);
    return {digits[byte >> 4], digits[byte & 0xf]};
  }

  void check_options(const PbmReadOptions& options) const {
    if (!(options.scale > 0) || !std::isfinite(options.scale)) {
      fail(0, "PBM scale must be a positive finite number of map units per pixel");
    }
    if (!(options.robot_half_size >= 0) || !std::isfinite(options.robot_half_size)) {
      fail(0, "robot half-size must be finite and >= 0");
    }
  }

  bool at_end() const { return position_ >= data_.size(); }

  // Whitespace and '#' comments (to the end of the line), counting lines.
  void skip_separators() {
    while (!at_end()) {
      const char c = data_[position_];
      if (c == '#') {
        while (!at_end() && data_[position_] != '\n') ++position_;
      } else if (is_pbm_space(c)) {
        // A newline ending the data starts no line, so truncation is reported on the last one.
        if (c == '\n' && position_ + 1 < data_.size()) ++line_;
        ++position_;
      } else {
        return;
      }
    }
  }

  std::size_t read_dimension(const std::string& name) {
    skip_separators();
    if (at_end()) fail(line_, "truncated header: missing the " + name);
    const char* const begin = data_.data() + position_;
    const char* const end = data_.data() + data_.size();
    std::size_t value = 0;
    const auto [ptr, error] = std::from_chars(begin, end, value);
    if (error == std::errc::result_out_of_range) fail(line_, "bad dimensions: the " + name + " is too large");
    if (error != std::errc{} || (ptr != end && !is_pbm_space(*ptr) && *ptr != '#')) {
      fail(line_, "bad dimensions: the " + name + " must be a positive integer");
    }
    if (value == 0) fail(line_, "bad dimensions: the " + name + " must be positive, got 0");
    position_ = static_cast<std::size_t>(ptr - data_.data());
    return value;
  }

  // P1: one '0' or '1' per pixel, with whitespace and comments anywhere between them.
  void read_plain_pixels(OccupancyGrid& grid) {
    const std::size_t pixel_count = grid.width() * grid.height();
    for (std::size_t i = 0; i < pixel_count; ++i) {
      skip_separators();
      if (at_end()) {
        fail(line_,
             "truncated pixel data: expected " + std::to_string(pixel_count) + " pixels, got " + std::to_string(i));
      }
      const char c = data_[position_++];
      if (c != '0' && c != '1') {
        fail(line_, "bad pixel '" + printable(std::string_view(&c, 1)) + "' (expected 0 or 1)");
      }
      grid.set_blocked(i % grid.width(), i / grid.width(), c == '1');
    }
  }

  // P4: a single whitespace after the height, then rows of ceil(W/8) bytes, the first
  // pixel in the most significant bit; the padding bits at the end of a row mean nothing.
  void read_raw_pixels(OccupancyGrid& grid) {
    if (at_end() || !is_pbm_space(data_[position_]))
      fail(line_, "truncated header: missing whitespace after the height");
    ++position_;
    const std::size_t row_bytes = (grid.width() + 7) / 8;
    const std::size_t expected = row_bytes * grid.height();
    const std::size_t available = data_.size() - position_;
    if (available < expected) {
      fail(0,
           "truncated pixel data: expected " + std::to_string(expected) + " bytes, got " + std::to_string(available));
    }
    for (std::size_t r = 0; r < grid.height(); ++r) {
      const std::size_t row_start = position_ + r * row_bytes;
      for (std::size_t c = 0; c < grid.width(); ++c) {
        const auto byte = static_cast<unsigned char>(data_[row_start + c / 8]);
        grid.set_blocked(c, r, (byte >> (7 - c % 8)) & 1U);
      }
    }
  }

  std::string data_;
  const std::string& source_;
  std::size_t position_ = 0;
  std::size_t line_ = 1;
};

}  // namespace

Map parse_pbm_map(std::istream& in, const std::string& source, const PbmReadOptions& options) {
  std::string data{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return PbmParser(std::move(data), source).parse(options);
}

Map read_pbm_map(const std::filesystem::path& path, const PbmReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapError(path.string(), 0, "cannot open the file");
  return parse_pbm_map(in, path.string(), options);
}

}  // namespace replan::geometry
