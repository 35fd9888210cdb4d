#include "geometry/maps/map_reader.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "geometry/maps/map_error.h"
#include "geometry/maps/movingai_map_reader.h"
#include "geometry/maps/pbm_map_reader.h"
#include "geometry/maps/text_map_reader.h"

namespace replan::geometry {

namespace {

// A bound on what a map file may hold: 64 MiB is a raw PBM of 2^29 pixels, 64 times the
// largest MovingAI grid (1024 x 1024 cells of one byte), far beyond any map in use.
constexpr std::size_t max_map_bytes = std::size_t{64} << 20;

enum class MapFormat { text, pbm, movingai, unknown };

MapFormat format_by_content(std::string_view content) {
  if (content.starts_with("P1") || content.starts_with("P4")) return MapFormat::pbm;
  if (content.starts_with("type ")) return MapFormat::movingai;
  // The text format allows comments and blank lines before its header.
  std::size_t line_start = 0;
  while (line_start < content.size()) {
    const std::size_t line_end = std::min(content.find('\n', line_start), content.size());
    const std::string_view line = content.substr(line_start, line_end - line_start);
    const std::size_t first = line.find_first_not_of(" \t\r\f\v");
    if (first != std::string_view::npos && line[first] != '#') {
      return line.substr(first).starts_with("replan-map") ? MapFormat::text : MapFormat::unknown;
    }
    line_start = line_end + 1;
  }
  return MapFormat::unknown;
}

MapFormat format_by_extension(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension == ".rmap") return MapFormat::text;
  if (extension == ".pbm") return MapFormat::pbm;
  if (extension == ".map") return MapFormat::movingai;
  return MapFormat::unknown;
}

}  // namespace

Map read_map(const std::filesystem::path& path, const MapReadOptions& options) {
  const std::string source = path.string();
  if (path.empty()) throw MapError(source, 0, "no map file named (an empty path)");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw MapError(source, 0, "cannot open the file");
  // Read in chunks up to the limit: an endless file (/dev/zero) stops there instead of
  // exhausting memory.
  std::string content;
  std::array<char, 1 << 16> chunk{};
  while (file.read(chunk.data(), chunk.size()) || file.gcount() > 0) {
    content.append(chunk.data(), static_cast<std::size_t>(file.gcount()));
    if (content.size() > max_map_bytes) {
      throw MapError(source, 0, "larger than " + std::to_string(max_map_bytes >> 20) + " MiB: not a map replan reads");
    }
  }
  if (file.bad()) throw MapError(source, 0, "cannot read the file");

  MapFormat format = format_by_content(content);
  if (format == MapFormat::unknown) format = format_by_extension(path);
  std::istringstream in(std::move(content));
  switch (format) {
    case MapFormat::text:
      return parse_text_map(in, source, options.robot_half_size);
    case MapFormat::pbm:
      return parse_pbm_map(in, source, {options.pbm_scale, options.robot_half_size.value_or(0)});
    case MapFormat::movingai:
      return parse_movingai_map(in, source, options.robot_half_size.value_or(0));
    case MapFormat::unknown:
      break;
  }
  throw MapError(source, 0,
                 "unknown map format: expected a replan text map (.rmap), a PBM image (.pbm) or a MovingAI map (.map)");
}

}  // namespace replan::geometry
