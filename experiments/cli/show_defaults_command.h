// `replan show-defaults`: an annotated scenario file holding every key at its default,
// which reads back as Scenario{}: the meaning of each key as a comment, then
// `key = default`.
#pragma once

#include <ostream>

namespace replan::experiments {

void show_defaults(std::ostream& out);

}  // namespace replan::experiments
