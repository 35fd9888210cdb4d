// What every map reader throws (geometry/file_error.h gives its form).
#pragma once

#include "geometry/base/file_error.h"

namespace replan::geometry {

class MapError : public FileError {
 public:
  using FileError::FileError;
};

}  // namespace replan::geometry
