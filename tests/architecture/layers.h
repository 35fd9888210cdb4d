// The layers of replan, lowest first, and which folders each may include: the folders of
// the design (DESIGN.md) as data, so that one test holds the sources to them.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace replan::test_support {

struct Layer {
  std::string folder;                 // relative to the source root, e.g. "experiments/sim"
  std::vector<std::string> includes;  // folders it may include besides its own
};

const std::vector<Layer>& layers();

// A source file's include that its layer may not make.
struct LayerViolation {
  std::string file;
  int line = 0;
  std::string included;
};

// The includes of `text` (the contents of `file`, a path relative to the source root)
// that break the layering; a file outside every declared layer is one violation itself.
std::vector<LayerViolation> layer_violations(const std::string& file, std::string_view text);

}  // namespace replan::test_support
