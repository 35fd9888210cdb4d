#include "experiments/runner/experiment_shard.h"

#include <charconv>
#include <optional>
#include <stdexcept>

namespace replan::experiments {
namespace {

std::optional<std::size_t> parse_count(std::string_view text) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

ShardSpec parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  const std::optional<std::size_t> index = parse_count(text.substr(0, slash));
  const std::optional<std::size_t> count =
      slash == std::string_view::npos ? std::nullopt : parse_count(text.substr(slash + 1));
  if (!index || !count) throw std::invalid_argument("shard '" + std::string(text) + "' is not K/N, e.g. 3/10");
  if (*count == 0 || *index == 0 || *index > *count) {
    throw std::invalid_argument("shard '" + std::string(text) + "' needs 1 <= K <= N");
  }
  return {*index, *count};
}

}  // namespace replan::experiments
