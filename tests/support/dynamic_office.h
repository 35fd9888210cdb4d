// The thesis's dynamic setting on map 1, built in code: the closed-loop check of a
// planner among moving obstacles.
#pragma once

#include "experiments/scenario/scenario.h"

namespace replan::testing {

// data/maps/office.rmap, 30 moving obstacles starting where the thesis's figure draws them.
experiments::Scenario dynamic_office(double cutoff_seconds);

}  // namespace replan::testing
