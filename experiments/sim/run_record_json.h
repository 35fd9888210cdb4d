// A run's record as one line of JSON (`replan run`), written by nlohmann-json so that any
// name is escaped correctly. JSON has no infinity or NaN: such a value is written as null
// and named, with what it was, in a "non_finite" object ({"min_clearance": "inf"}), which
// is absent when every number is finite.
#pragma once

#include <iosfwd>

#include "experiments/sim/run_record.h"

namespace replan::experiments {

void write_json(const RunRecord& record, std::ostream& out);

}  // namespace replan::experiments
