#include "planners/ompl/counting_nearest_neighbors.h"

#include <stdexcept>

namespace replan::planners::ompl_bridge {

thread_local geometry::LookupCounter* LookupCounterSlot::current_ = nullptr;

geometry::LookupCounter& LookupCounterSlot::current() {
  if (!current_) throw std::logic_error("an OMPL index was built outside a LookupCounterSlot");
  return *current_;
}

}  // namespace replan::planners::ompl_bridge
