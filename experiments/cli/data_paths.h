// Where the files `replan` reads at run time are: the thesis's numbers, the plot scripts,
// the paper's sources, the bundled experiment and scenario files. They sit under one root
// laid out as the source tree is (data/reference, experiments/report/plots, paper,
// data/experiments, data/scenarios).
#pragma once

#include <filesystem>

namespace replan::experiments {

struct DataPaths {
  std::filesystem::path root;
  std::filesystem::path reference() const { return root / "data" / "reference"; }
  std::filesystem::path plots() const { return root / "experiments" / "report" / "plots"; }
  std::filesystem::path paper() const { return root / "paper"; }
  std::filesystem::path experiments() const { return root / "data" / "experiments"; }
  std::filesystem::path scenarios() const { return root / "data" / "scenarios"; }
};

// The root is, first found: $REPLAN_DATA_DIR; PREFIX/share/replan for a program installed
// as PREFIX/bin/replan (wherever PREFIX has moved); the source tree the program was built
// from, for a program run from its build folder.
DataPaths data_paths();

// The same choice with its inputs given, for the tests: `environment` is the value of
// REPLAN_DATA_DIR (empty when unset), `program` the running executable's path.
DataPaths data_paths(const std::filesystem::path& environment, const std::filesystem::path& program,
                     const std::filesystem::path& source_tree);

}  // namespace replan::experiments
