// `--shard K/N`: the K-th of N deterministic parts of an experiment's runs, for spreading
// one experiment over machines (a Slurm job array, GNU Parallel). Part K holds the runs
// whose position in the full sorted list is K - 1 modulo N, so every part gets a mix of
// scenarios and planners and the parts together hold every run once.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace replan::experiments {

struct ShardSpec {
  std::size_t index = 1;  // K, from 1
  std::size_t count = 1;  // N

  bool holds(std::size_t position) const { return position % count == index - 1; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// Parses "K/N" with 1 <= K <= N; throws std::invalid_argument with the reason otherwise.
ShardSpec parse_shard(std::string_view text);

}  // namespace replan::experiments
