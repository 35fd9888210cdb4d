// `replan merge OUT FOLDER...`: joins the output folders of an experiment's shards (or of
// any runs of the same scenarios) into one, as if one invocation had made every run.
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

namespace replan::experiments {

struct MergeOutcome {
  std::size_t rows = 0;
  std::size_t duplicates = 0;  // the same run in two folders, with the same results
};

// Writes OUT/runs.csv (rows sorted by scenario, planner, run) and OUT/manifest.toml (the
// folders' experiments, scenarios and invocations, and this merge). Throws
// std::runtime_error, writing nothing, if OUT already holds runs, a folder lacks its
// runs.csv or manifest, the folders ran a scenario with different settings, or a run is
// in two folders with different results (the CPU seconds of a run aside: they are never
// the same twice).
MergeOutcome merge_folders(const std::filesystem::path& out, const std::vector<std::filesystem::path>& folders);

}  // namespace replan::experiments
