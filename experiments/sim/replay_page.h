// A replay as one self-contained HTML page: the page template (replay_page.html, compiled
// into the program) with the replay's JSON inside, so the file can be moved, mailed or
// opened offline.
#pragma once

#include <ostream>

#include "experiments/sim/run_replay.h"

namespace replan::experiments {

void write_replay_page(const RunReplay& replay, std::ostream& out);

}  // namespace replan::experiments
