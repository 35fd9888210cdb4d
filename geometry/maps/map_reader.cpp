#include "geometry/maps/map_reader.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>

#include "geometry/maps/map_error.h"
#include "geometry/maps/movingai_map_reader.h"
#include "geometry/maps/pbm_map_reader.h"
#include "geometry/maps/text_map_reader.h"

namespace replan::geometry {

namespace {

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
  std::ifstream file(path, std::ios::binary);
  if (!file) throw MapError(source, 0, "cannot open the file");
  std::string content{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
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
