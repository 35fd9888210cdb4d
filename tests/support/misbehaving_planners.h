// Planners that fail on purpose the ways a planner with a bug can: they crash, never
// return, allocate without bound, or end their process. For the runner's guards.
#pragma once

#include "planners/catalogue/planner_catalogue.h"

namespace replan::testing {

enum class Misbehaviour {
  segfault,              // touches memory it may not: the process dies by SIGSEGV
  endless_loop,          // plan() never returns (it sleeps, to spare the machine)
  unbounded_allocation,  // allocates until an allocation fails (untouched, so it costs no memory)
  exit,                  // ends the process with status 3, as a sanitizer's report does
};

// A description naming it "misbehaving-" and what it does, with no parameters.
planners::PlannerDescription misbehaving_planner(Misbehaviour misbehaviour);

}  // namespace replan::testing
