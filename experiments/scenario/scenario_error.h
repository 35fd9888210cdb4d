// What the scenario and experiment readers throw, for the file they read or a file it
// names (geometry/file_error.h gives its form).
#pragma once

#include "geometry/base/file_error.h"

namespace replan::experiments {

class ScenarioError : public FileError {
 public:
  using FileError::FileError;
};

}  // namespace replan::experiments
