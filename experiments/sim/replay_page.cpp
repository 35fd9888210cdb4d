#include "experiments/sim/replay_page.h"

#include <stdexcept>
#include <string_view>

#include "experiments/sim/replay_page_html.h"

namespace replan::experiments {

void write_replay_page(const RunReplay& replay, std::ostream& out) {
  constexpr std::string_view page = replay_page_html;
  constexpr std::string_view placeholder = "{{replay}}";
  // Found at run time: under the sanitizers GCC cannot evaluate find() in a constant
  // expression on the embedded page.
  const std::size_t at = page.find(placeholder);
  if (at == std::string_view::npos) throw std::logic_error("replay_page.html has no {{replay}} for the replay's JSON");
  out << page.substr(0, at);
  replay.write_json(out);
  out << page.substr(at + placeholder.size());
}

}  // namespace replan::experiments
