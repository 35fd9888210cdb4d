#include "geometry/maps/obstacle.h"

namespace replan::geometry {

std::string_view to_string(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::static_obstacle:
      return "static";
    case ObstacleKind::moving:
      return "moving";
    case ObstacleKind::hidden:
      return "hidden";
  }
  return "unknown";
}

}  // namespace replan::geometry
