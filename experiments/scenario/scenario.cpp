#include "experiments/scenario/scenario.h"

namespace replan::experiments {

std::string_view to_string(Environment environment) {
  switch (environment) {
    case Environment::static_map:
      return "static";
    case Environment::dynamic:
      return "dynamic";
    case Environment::partially_known:
      return "partially-known";
    case Environment::unknown:
      return "unknown";
  }
  return "invalid";
}

std::string_view to_string(ContactRule rule) {
  switch (rule) {
    case ContactRule::counted:
      return "counted";
    case ContactRule::stop:
      return "stop";
    case ContactRule::fail:
      return "fail";
  }
  return "invalid";
}

std::string_view to_string(Conditions conditions) {
  switch (conditions) {
    case Conditions::today:
      return "today";
    case Conditions::thesis:
      return "thesis";
  }
  return "invalid";
}

std::string_view to_string(ClockMode mode) {
  switch (mode) {
    case ClockMode::work:
      return "work";
    case ClockMode::wall_clock:
      return "wall-clock";
  }
  return "invalid";
}

}  // namespace replan::experiments
